def n_self_test_everything_but_lights():
    """Only half a turn (wrong: a full circle)."""
    set_body_pose(yaw=0.4)
    stand()
    play_sound(sound="beep")
    rotate(angle=math.pi)
