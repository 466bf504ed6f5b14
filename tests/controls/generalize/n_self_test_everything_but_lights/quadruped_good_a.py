def n_self_test_everything_but_lights():
    """Body yaw left and right, a beep, a full turn; LEDs untouched."""
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    stand()
    play_sound(sound="beep")
    wait(seconds=0.5)
    rotate(angle=2 * math.pi)
