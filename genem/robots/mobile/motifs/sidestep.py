def sidestep(side: str = "left", metres: float = 0.5, speed: float = 0.3):
    """Sidestep: shift sideways to one side by a distance, ending facing the same way, to make room.

    side: side
    metres: 0.1..1.5 m
    speed: 0.1..0.6 m/s
    """
    sign = 1.0 if side == "left" else -1.0
    rotate(angle=sign * math.pi / 2, speed=1.2)
    move_forward(distance=metres, speed=speed)
    rotate(angle=-sign * math.pi / 2, speed=1.2)
