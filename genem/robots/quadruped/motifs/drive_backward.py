def drive_backward(metres: float = 0.5, speed: float = 0.3):
    """Walk backward: walk straight back a given distance, without turning round.

    metres: 0.1..5.0 m
    speed: 0.1..1.0 m/s
    """
    walk(distance=-metres, speed=speed)
