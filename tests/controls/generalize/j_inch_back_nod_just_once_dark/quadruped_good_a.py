def j_inch_back_nod_just_once_dark():
    """Walk back 0.3 m, then one body nod."""
    walk(distance=-0.3, speed=0.2)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
