def b_nod_once_then_shake(pitch: float = 0.3, yaw: float = 0.4):
    """One body nod (pitch), then twist the body left-right-left as a shake, then stand square."""
    set_body_pose(pitch=pitch, speed_scale=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.8)
    set_body_pose(yaw=yaw, speed_scale=0.8)
    set_body_pose(yaw=-yaw, speed_scale=0.8)
    set_body_pose(yaw=yaw, speed_scale=0.8)
    stand(speed_scale=0.8)
