def drive_circle(radius: float = 0.5, side: str = "left", speed: float = 0.4):
    """Walk in a circle: one loop around a centre beside the robot, ending where it started, facing the same way.

    radius: 0.3..2.0 m
    side: side
    speed: 0.1..0.8 m/s
    """
    sign = 1.0 if side == "left" else -1.0
    step = 2.0 * math.pi / 12
    chord = 2.0 * radius * math.sin(step / 2)
    rotate(angle=sign * step / 2, speed=1.0)
    for i in range(12):
        walk(distance=chord, speed=speed)
        rotate(angle=sign * (step if i < 11 else step / 2), speed=1.0)
