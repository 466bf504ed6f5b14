def e_two_slow_nods_then_shake():
    """Two nods lowering the body a little, then a wider shake."""
    set_body_pose(height=-0.05, pitch=0.35, speed_scale=0.3)
    stand(speed_scale=0.3)
    set_body_pose(height=-0.05, pitch=0.35, speed_scale=0.3)
    stand(speed_scale=0.3)
    set_body_pose(yaw=-0.45, speed_scale=1.0)
    set_body_pose(yaw=0.45, speed_scale=1.0)
    stand(speed_scale=1.0)
