def shake_head(times: int = 2, angle: float = 0.35, speed: float = 0.8):
    """Shake head: disagree, say no, refuse (twists the body left and right).

    times: 1..10
    angle: 0.2..0.5 rad
    speed: 0.2..1.0
    """
    for i in range(times):
        set_body_pose(yaw=angle, speed_scale=speed)
        set_body_pose(yaw=-angle, speed_scale=speed)
    set_body_pose(yaw=0.0, speed_scale=speed)
