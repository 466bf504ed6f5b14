def e_two_slow_nods_then_shake():
    """Two slow nods, then one shake."""
    for i in range(2):
        tilt_head(angle=0.4, speed=0.6)
        tilt_head(angle=0.0, speed=0.6)
    pan_head(angle=0.5, speed=1.5)
    pan_head(angle=-0.5, speed=1.5)
    pan_head(angle=0.0, speed=1.5)
