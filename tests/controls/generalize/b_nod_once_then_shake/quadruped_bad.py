def b_nod_once_then_shake(pitch: float = 0.3, yaw: float = 0.4, times: int = 2):
    """Nod, then shake (wrong: it nods twice)."""
    for i in range(times):
        set_body_pose(pitch=pitch, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
    set_body_pose(yaw=yaw, speed_scale=0.8)
    set_body_pose(yaw=-yaw, speed_scale=0.8)
    stand(speed_scale=0.8)
