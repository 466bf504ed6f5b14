def t_nod_twice_looking_left():
    """Stays looking left at the end (wrong: it must face the front again)."""
    set_body_pose(yaw=0.45)
    for i in range(2):
        set_body_pose(pitch=0.3, yaw=0.45)
        set_body_pose(yaw=0.45)
