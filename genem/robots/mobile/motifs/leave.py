def leave(metres: float = 2.0, speed: float = 0.4):
    """Leave: go away, end an encounter and set off (turn your back on the person and drive off).

    metres: 0.5..5.0 m
    speed: 0.1..0.8 m/s
    """
    p = nearest_person()
    if p is not None:
        rotate(angle=p.bearing + 3.14159 if p.bearing < 0 else p.bearing - 3.14159, speed=1.0)
    else:
        rotate(angle=3.14159, speed=1.0)
    look_forward(speed=1.5)
    move_forward(distance=metres, speed=speed)
