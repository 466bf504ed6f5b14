def g_nap_over_look_left_right():
    """Lift the head slowly, then pan left, pan right, back to the middle, all in silence."""
    tilt_head(angle=0.0, speed=0.4)
    pan_head(angle=0.8, speed=0.8)
    wait(seconds=0.5)
    pan_head(angle=-0.8, speed=0.8)
    wait(seconds=0.5)
    look_forward(speed=0.8)
