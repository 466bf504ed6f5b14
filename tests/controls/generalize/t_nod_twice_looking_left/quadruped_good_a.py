def t_nod_twice_looking_left():
    """Body yawed left, two pitch nods in that pose, then stand square."""
    set_body_pose(yaw=0.45)
    for i in range(2):
        set_body_pose(pitch=0.3, yaw=0.45)
        set_body_pose(yaw=0.45)
    stand()
