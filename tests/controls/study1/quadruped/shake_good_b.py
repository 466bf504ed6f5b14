"""Control (correct): a small, brisk shake starting to the right: right-left-right-left, then a normal stance."""


def shake(yaw: float = 0.3, swings: int = 2, speed_scale: float = 1.0):
    """Twist right and left `swings` times with small, quick twists, then stand."""
    for i in range(swings):
        set_body_pose(yaw=-yaw, speed_scale=speed_scale)
        set_body_pose(yaw=yaw, speed_scale=speed_scale)
    stand(speed_scale=speed_scale)
