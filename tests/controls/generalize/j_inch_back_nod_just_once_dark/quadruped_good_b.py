def j_inch_back_nod_just_once_dark():
    """Step back 0.3 m with translate, then a slow single nod."""
    translate(forward=-0.3, speed=0.15)
    wait(seconds=0.3)
    set_body_pose(pitch=0.3, speed_scale=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
