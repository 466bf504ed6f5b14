def drive_forward(metres: float = 1.0, speed: float = 0.5):
    """Walk forward: go (walk) straight ahead a given distance.

    metres: 0.1..5.0 m
    speed: 0.1..1.0 m/s
    """
    walk(distance=metres, speed=speed)
