def glance(side: str = "left", degrees: float = 45.0, seconds: float = 1.0):
    """Glance: a quick look to one side (to notice or point out something there), then back ahead.

    side: side
    degrees: 10..65 deg
    seconds: 0.0..10.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    pan_head(angle=sign * math.radians(degrees), duration=0.3)
    wait(seconds=seconds)
    pan_head(angle=0.0, duration=0.4)
