def o_alternate_glances_l_r_l_r():
    """Only three glances, left, right, left (wrong: four)."""
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    set_body_pose(yaw=0.4)
    set_body_pose()
