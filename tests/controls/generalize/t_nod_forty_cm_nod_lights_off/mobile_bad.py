def t_nod_forty_cm_nod_lights_off():
    """Both nods before driving (wrong order)."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    move_forward(distance=0.4)
