def x_three_quick_nods_one_slow():
    """Quick nods at the default speed, then a slow one with a hold at the bottom."""
    for i in range(3):
        set_body_pose(pitch=0.25)
        stand()
    wait(seconds=0.3)
    set_body_pose(pitch=0.3, speed_scale=0.3)
    wait(seconds=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
