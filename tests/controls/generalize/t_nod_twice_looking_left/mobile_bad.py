def t_nod_twice_looking_left():
    """Nods first and looks left afterwards (wrong: the nods come while looking left)."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    pan_head(angle=0.8)
    look_forward()
