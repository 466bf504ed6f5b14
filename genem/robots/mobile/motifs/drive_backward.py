def drive_backward(metres: float = 0.5, speed: float = 0.3):
    """Drive backward: reverse straight back by a distance, still facing the same way.

    metres: 0.05..5.0 m
    speed: 0.05..0.8 m/s
    """
    move_forward(distance=-metres, speed=speed)
