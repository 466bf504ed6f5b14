def n_self_test_everything_but_lights():
    """Head left and right, a beep, a full turn; lights untouched."""
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    look_forward()
    play_sound(sound="beep")
    wait(seconds=0.5)
    rotate(angle=2 * math.pi)
