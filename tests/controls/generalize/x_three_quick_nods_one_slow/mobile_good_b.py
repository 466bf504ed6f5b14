def x_three_quick_nods_one_slow():
    """Quick nods at the default speed, then a slow one with a hold at the bottom."""
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    wait(seconds=0.4)
    tilt_head(angle=0.3, speed=0.5)
    wait(seconds=0.4)
    tilt_head(angle=0.0, speed=0.5)
