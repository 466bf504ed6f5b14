def zigzag(legs: int = 4, metres: float = 0.5, degrees: float = 45.0, speed: float = 0.3):
    """Drive in a zigzag: short straight legs that swing left and right of the way ahead, ending facing ahead.

    legs: 2..8
    metres: 0.2..1.5 m
    degrees: 20..70 deg
    speed: 0.1..0.6 m/s
    """
    swing = math.radians(degrees)
    rotate(angle=swing, speed=1.0)
    for i in range(legs):
        move_forward(distance=metres, speed=speed)
        if i < legs - 1:
            rotate(angle=(-2.0 if i % 2 == 0 else 2.0) * swing, speed=1.0)
    rotate(angle=swing if legs % 2 == 0 else -swing, speed=1.0)
