def t_nod_forty_cm_nod_lights_off():
    """Quick deep nods around two 20 cm legs, with the light explicitly off."""
    lights_off()
    tilt_head(angle=0.4, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    move_forward(distance=0.2, speed=0.3)
    move_forward(distance=0.2, speed=0.3)
    wait(seconds=0.3)
    tilt_head(angle=0.4, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
