"""Control (wrong): the body only ever twists to one side and back: a glance, not a shake."""


def shake(yaw: float = 0.4, times: int = 2):
    """Twist to the left and back to centre, twice."""
    for i in range(times):
        set_body_pose(yaw=yaw, speed_scale=0.9)
        set_body_pose(yaw=0.0, speed_scale=0.9)
