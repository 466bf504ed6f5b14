def o_alternate_glances_l_r_l_r():
    """Body twisted left, right, left, right, then level."""
    for i in range(2):
        set_body_pose(yaw=0.4)
        set_body_pose(yaw=-0.4)
    set_body_pose()
