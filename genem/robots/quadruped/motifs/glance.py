def glance(side: str = "left", degrees: float = 27.0, seconds: float = 1.0):
    """Glance: take a quick look to one side and back by twisting the body, e.g. to notice something (feet stay put).

    side: side
    degrees: 10..28 deg
    seconds: 0.0..10.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    set_body_pose(yaw=sign * math.radians(degrees), speed_scale=1.0)
    wait(seconds=seconds)
    set_body_pose(yaw=0.0, speed_scale=1.0)
