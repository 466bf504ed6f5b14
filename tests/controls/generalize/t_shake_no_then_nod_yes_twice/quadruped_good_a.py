def t_shake_no_then_nod_yes_twice():
    """Body-yaw shake, then two body-pitch nods."""
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    stand()
    for i in range(2):
        set_body_pose(pitch=0.3)
        stand()
