def v_look_left_and_back_three_times():
    """Twist the body left and back, three times."""
    for i in range(3):
        set_body_pose(yaw=0.4)
        set_body_pose(yaw=0.0)
