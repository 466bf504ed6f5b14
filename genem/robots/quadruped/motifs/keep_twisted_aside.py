def keep_twisted_aside(side: str = "left", degrees: float = 25.0):
    """Keep twisted aside: twist the body to look to one side and hold it, walking too (look_ahead undoes it).

    side: side
    degrees: 5..28 deg
    """
    sign = 1.0 if side == "left" else -1.0
    set_body_pose(yaw=sign * math.radians(degrees), speed_scale=0.6)
