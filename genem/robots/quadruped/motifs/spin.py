def spin(turns: int = 1, side: str = "left", speed: float = 1.2):
    """Spin: turn full circles on the spot, for joy, showing off or a playful dance.

    turns: 1..5
    side: side
    speed: 0.3..1.2 rad/s
    """
    sign = 1.0 if side == "left" else -1.0
    for i in range(turns):
        rotate(angle=sign * 2 * math.pi, speed=speed)
