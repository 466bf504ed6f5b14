def h_up_right_left_base_still():
    """Up, then left before right (wrong order)."""
    tilt_head(angle=-0.4)
    tilt_head(angle=0.0)
    pan_head(angle=0.7)
    pan_head(angle=-0.7)
    look_forward()
