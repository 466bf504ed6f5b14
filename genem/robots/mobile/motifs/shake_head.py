def shake_head(times: int = 2, angle: float = 0.5, speed: float = 2.5):
    """Shake the head: disagree, say no, refuse (silent left-right head shakes, ending centred).

    times: 1..10
    angle: 0.2..1.2 rad
    speed: 0.5..3.0 rad/s
    """
    for i in range(times):
        pan_head(angle=angle, speed=speed)
        pan_head(angle=-angle, speed=speed)
    pan_head(angle=0.0, speed=speed)
