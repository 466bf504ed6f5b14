def glance(side: str = "left", degrees: float = 45.0, seconds: float = 1.0, speed: float = 2.0):
    """Glance: a quick look to one side (to notice or point out something there), then back ahead.

    side: side
    degrees: 10..140 deg
    seconds: 0.0..10.0 s
    speed: 0.5..3.0 rad/s
    """
    sign = 1.0 if side == "left" else -1.0
    pan_head(angle=sign * math.radians(degrees), speed=speed)
    wait(seconds=max(0.0, seconds - math.radians(degrees) / speed))  # the look lasts about seconds, the turn included
    pan_head(angle=0.0, speed=speed)
