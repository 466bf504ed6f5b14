def n_first_purple_second_confused_finally_shake():
    """Purple kept on for the whole act; a quicker double shake once the sound has started."""
    set_leds(color="purple", brightness=0.7)
    wait(seconds=0.8)
    play_sound(sound="confused")
    wait(seconds=0.5)
    for i in range(2):
        set_body_pose(yaw=0.35, speed_scale=0.9)
        set_body_pose(yaw=-0.35, speed_scale=0.9)
    set_body_pose(speed_scale=0.9)
    leds_off()
