def x_three_quick_nods_one_slow():
    """Four nods all at the same quick pace."""
    for i in range(4):
        tilt_head(angle=0.3, speed=2.5)
        tilt_head(angle=0.0, speed=2.5)
