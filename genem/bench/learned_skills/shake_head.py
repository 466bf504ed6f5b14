def shake_head(yaw: float = 0.35, times: int = 2):
    """Shake 'no' with the body: twist left and right a few times."""
    for i in range(times):
        set_body_pose(yaw=yaw, speed_scale=1.0)
        set_body_pose(yaw=-yaw, speed_scale=1.0)
    set_body_pose(yaw=0.0, speed_scale=1.0)
