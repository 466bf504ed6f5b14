def e_two_slow_nods_then_shake():
    """Two deep slow nods, a pause, then a right-left shake."""
    tilt_head(angle=0.5, speed=0.5)
    tilt_head(angle=-0.05, speed=0.5)
    tilt_head(angle=0.5, speed=0.5)
    look_forward(speed=0.5)
    wait(seconds=0.5)
    pan_head(angle=-0.6, speed=2.0)
    pan_head(angle=0.6, speed=2.0)
    look_forward(speed=2.0)
