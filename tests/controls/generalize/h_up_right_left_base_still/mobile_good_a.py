def h_up_right_left_base_still():
    """Head up, then right, then left, then back to centre; the base never moves."""
    tilt_head(angle=-0.4)
    tilt_head(angle=0.0)
    pan_head(angle=-0.7)
    pan_head(angle=0.7)
    look_forward()
