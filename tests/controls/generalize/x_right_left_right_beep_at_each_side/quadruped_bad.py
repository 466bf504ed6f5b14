def x_right_left_right_beep_at_each_side():
    """Starts to the left instead of the right."""
    set_body_pose(yaw=0.45)
    play_sound(sound="beep")
    wait(seconds=0.3)
    set_body_pose(yaw=-0.45)
    play_sound(sound="beep")
    wait(seconds=0.3)
    set_body_pose(yaw=0.45)
    play_sound(sound="beep")
    wait(seconds=0.3)
    stand()
