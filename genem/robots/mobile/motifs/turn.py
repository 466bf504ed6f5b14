def turn(side: str = "left", degrees: float = 90.0, speed: float = 1.0):
    """Turn: rotate the whole robot in place to the left or right by an angle.

    side: side
    degrees: 1..360 deg
    speed: 0.1..1.5 rad/s
    """
    sign = 1.0 if side == "left" else -1.0
    rotate(angle=sign * math.radians(degrees), speed=speed)
