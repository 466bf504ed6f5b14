def f_glance_right_half_second():
    """A quick 30 degree glance."""
    pan_head(angle=-math.radians(30), speed=2.5)
    wait(seconds=0.4)
    pan_head(angle=0.0, speed=2.5)
