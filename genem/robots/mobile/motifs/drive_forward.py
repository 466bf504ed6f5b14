def drive_forward(metres: float = 1.0, speed: float = 0.4):
    """Drive forward: move straight ahead by a distance.

    metres: 0.05..5.0 m
    speed: 0.05..0.8 m/s
    """
    move_forward(distance=metres, speed=speed)
