def keep_looking_aside(side: str = "left", degrees: float = 45.0, speed: float = 2.0):
    """Keep looking aside: turn the head to one side and leave it there for the steps after (look_forward undoes it).

    side: side
    degrees: 10..140 deg
    speed: 0.5..3.0 rad/s
    """
    sign = 1.0 if side == "left" else -1.0
    pan_head(angle=sign * math.radians(degrees), speed=speed)
