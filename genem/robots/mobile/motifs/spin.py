def spin(turns: float = 1.0, side: str = "left", speed: float = 1.5):
    """Spin: twirl around in place, full circles, for joy, play or showing off.

    turns: 0.25..5.0 turns
    side: side
    speed: 0.3..1.5 rad/s
    """
    sign = 1.0 if side == "left" else -1.0
    full = int(turns)
    for i in range(full):
        rotate(angle=sign * 2.0 * math.pi, speed=speed)
    rest = (turns - full) * 2.0 * math.pi
    if rest > 0.01:
        rotate(angle=sign * rest, speed=speed)
