def drive_figure_eight(radius: float = 0.35, side: str = "left", speed: float = 0.5):
    """Drive a figure of eight: one loop to one side, then one loop to the other, crossing where it started and
    ending there, facing the same way.

    radius: 0.3..1.5 m
    side: side
    speed: 0.1..0.6 m/s
    """
    first = 1.0 if side == "left" else -1.0
    step = 2.0 * math.pi / 8
    chord = 2.0 * radius * math.sin(step / 2)
    for sign in (first, -first):
        rotate(angle=sign * step / 2, speed=1.5)
        for i in range(8):
            move_forward(distance=chord, speed=speed)
            rotate(angle=sign * (step if i < 7 else step / 2), speed=1.5)
