def nod(times: int = 2, depth: float = 0.3, speed: float = 2.0):
    """Nod: agree, say yes, acknowledge or greet someone with a small or deep nod (silent head nods, down and back up).

    times: 1..10
    depth: 0.15..0.8 rad
    speed: 0.2..3.0 rad/s
    """
    tilt_head(angle=0.0, speed=speed)
    for i in range(times):
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
