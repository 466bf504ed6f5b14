def d_nod_three_then_once_more(times: int = 3, depth: float = 0.3):
    """Three nods, a one-second pause, and one more nod."""
    for i in range(times):
        tilt_head(angle=depth, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
    wait(seconds=1.0)
    tilt_head(angle=depth, speed=1.5)
    tilt_head(angle=0.0, speed=1.5)
