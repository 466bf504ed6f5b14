def v_look_left_and_back_three_times():
    """Full twist to the left with a hold, back with stand()."""
    for i in range(3):
        set_body_pose(yaw=0.5, speed_scale=0.8)
        wait(seconds=0.5)
        stand()
