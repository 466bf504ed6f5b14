def drive_square(metres: float = 1.0, side: str = "left", speed: float = 0.4):
    """Drive a square: four equal sides, turning at each corner, ending where it started, facing the same way.

    metres: 0.2..4.0 m
    side: side
    speed: 0.1..0.8 m/s
    """
    for i in range(4):
        move_forward(distance=metres, speed=speed)
        rotate(angle=1.5708 if side == "left" else -1.5708, speed=1.0)
