"""Control (correct): one shake, left-right-centre, twisting the body on planted feet."""


def shake(yaw: float = 0.4, speed_scale: float = 0.9):
    """Twist left, across to the right, and back to centre."""
    set_body_pose(yaw=yaw, speed_scale=speed_scale)
    set_body_pose(yaw=-yaw, speed_scale=speed_scale)
    set_body_pose(yaw=0.0, speed_scale=speed_scale)
