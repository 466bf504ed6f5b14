def j_inch_back_nod_just_once_dark():
    """Back 0.3 m in three small steps, a pause, then one deeper, slower nod."""
    for i in range(3):
        move_forward(distance=-0.1, speed=0.15)
    wait(seconds=0.5)
    tilt_head(angle=0.4, speed=0.8)
    tilt_head(angle=0.0, speed=0.8)
