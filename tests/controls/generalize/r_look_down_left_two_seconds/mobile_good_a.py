def r_look_down_left_two_seconds():
    """Pans left and tilts down, holds two seconds, looks forward."""
    pan_head(angle=0.6)
    tilt_head(angle=0.5)
    wait(seconds=2.0)
    look_forward()
