def h_up_right_left_base_still():
    """A slower look up, then right and left while still tilted up a little, and back to level and centre."""
    tilt_head(angle=-0.3, speed=0.8)
    pan_head(angle=-1.0, speed=1.0)
    pan_head(angle=1.0, speed=1.0)
    pan_head(angle=0.0, speed=1.0)
    tilt_head(angle=0.0, speed=0.8)
