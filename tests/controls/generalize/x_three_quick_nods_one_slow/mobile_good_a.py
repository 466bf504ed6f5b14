def x_three_quick_nods_one_slow():
    """Three nods at full speed, then one at 0.3 rad/s."""
    for i in range(3):
        tilt_head(angle=0.3, speed=2.5)
        tilt_head(angle=0.0, speed=2.5)
    tilt_head(angle=0.35, speed=0.35)
    tilt_head(angle=0.0, speed=0.35)
