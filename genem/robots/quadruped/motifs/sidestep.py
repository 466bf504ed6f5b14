def sidestep(side: str = "left", metres: float = 0.3, speed: float = 0.3):
    """Sidestep: step sideways without turning, to make room or to stay facing the same way.

    side: side
    metres: 0.1..1.5 m
    speed: 0.1..0.6 m/s
    """
    translate(forward=0.0, left=metres if side == "left" else -metres, speed=speed)
