def e_two_slow_nods_then_shake():
    """Two slow body nods, then a body shake."""
    for i in range(2):
        set_body_pose(pitch=0.3, speed_scale=0.4)
        set_body_pose(pitch=0.0, speed_scale=0.4)
    set_body_pose(yaw=0.4, speed_scale=0.8)
    set_body_pose(yaw=-0.4, speed_scale=0.8)
    stand(speed_scale=0.8)
