def stop_looking_aside(side: str = "left", degrees: float = 45.0):
    """Stop looking aside: turn back by as much as keep_looking_aside turned, facing the way you did before.

    side: side
    degrees: 10..180 deg
    """
    sign = 1.0 if side == "left" else -1.0
    rotate(angle=-sign * math.radians(degrees), speed=1.2)
