def x_three_quick_nods_one_slow():
    """Three fast body nods, then a slow one."""
    for i in range(3):
        set_body_pose(pitch=0.3, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
    set_body_pose(pitch=0.3, speed_scale=0.2)
    set_body_pose(pitch=0.0, speed_scale=0.2)
