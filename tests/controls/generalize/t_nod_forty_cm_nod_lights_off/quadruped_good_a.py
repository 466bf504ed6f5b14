def t_nod_forty_cm_nod_lights_off():
    """A body nod, a 40 cm walk, another body nod."""
    set_body_pose(pitch=0.3)
    stand()
    walk(distance=0.4)
    set_body_pose(pitch=0.3)
    stand()
