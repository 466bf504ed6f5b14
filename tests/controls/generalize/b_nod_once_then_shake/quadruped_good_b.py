def b_nod_once_then_shake(pitch: float = 0.25, yaw: float = 0.45, times: int = 2):
    """A gentle body nod, then two right-left shakes of the body."""
    set_body_pose(pitch=pitch, speed_scale=0.5)
    stand(speed_scale=0.5)
    for i in range(times):
        set_body_pose(yaw=-yaw, speed_scale=1.0)
        set_body_pose(yaw=yaw, speed_scale=1.0)
    stand(speed_scale=0.6)
