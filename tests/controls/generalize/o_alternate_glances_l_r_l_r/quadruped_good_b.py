def o_alternate_glances_l_r_l_r():
    """Quick alternating body twists, back to the centre after each, then stand."""
    for side in [1, -1, 1, -1]:
        set_body_pose(yaw=side * 0.35, speed_scale=1.0)
        wait(seconds=0.2)
        set_body_pose(yaw=0.0, speed_scale=1.0)
    stand()
