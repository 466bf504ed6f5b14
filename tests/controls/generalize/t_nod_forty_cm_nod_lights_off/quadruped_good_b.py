def t_nod_forty_cm_nod_lights_off():
    """Faster nods and a slow translate."""
    set_body_pose(pitch=0.25, speed_scale=1.0)
    set_body_pose(pitch=0.0, speed_scale=1.0)
    translate(forward=0.4, speed=0.2)
    set_body_pose(pitch=0.25, speed_scale=1.0)
    set_body_pose(pitch=0.0, speed_scale=1.0)
