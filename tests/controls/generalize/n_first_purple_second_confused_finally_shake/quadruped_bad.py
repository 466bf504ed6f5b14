def n_first_purple_second_confused_finally_shake():
    """Shakes first and makes the confused sound last (wrong order)."""
    set_leds(color="purple")
    wait(seconds=0.5)
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    stand()
    play_sound(sound="confused")
    wait(seconds=1.0)
