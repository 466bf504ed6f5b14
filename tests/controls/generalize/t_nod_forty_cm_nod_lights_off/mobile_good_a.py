def t_nod_forty_cm_nod_lights_off():
    """A nod, 40 cm forward, another nod."""
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    move_forward(distance=0.4)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
