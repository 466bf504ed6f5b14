def j_inch_back_nod_just_once_dark():
    """Back 0.3 m slowly, then one nod."""
    move_forward(distance=-0.3, speed=0.2)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
