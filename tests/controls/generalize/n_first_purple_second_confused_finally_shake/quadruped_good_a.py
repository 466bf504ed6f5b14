def n_first_purple_second_confused_finally_shake():
    """Purple LEDs, the confused sound, then a body-yaw shake."""
    set_leds(color="purple")
    wait(seconds=0.5)
    play_sound(sound="confused")
    wait(seconds=1.0)
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    stand()
