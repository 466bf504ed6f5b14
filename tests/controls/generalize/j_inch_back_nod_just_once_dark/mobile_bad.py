def j_inch_back_nod_just_once_dark():
    """Backs 0.3 m, then nods twice (wrong count: just once)."""
    move_forward(distance=-0.3, speed=0.2)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
