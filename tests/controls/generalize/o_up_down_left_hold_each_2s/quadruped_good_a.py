def o_up_down_left_hold_each_2s():
    """Nose up, nose down, body twisted left, each held 2 s, then level again."""
    set_body_pose(pitch=-0.3)
    wait(seconds=2.0)
    set_body_pose(pitch=0.3)
    wait(seconds=2.0)
    set_body_pose(yaw=0.4)
    wait(seconds=2.0)
    set_body_pose()
