def d_nod_three_then_once_more(times: int = 3, depth: float = 0.3):
    """Three nods, a pause, and the three again (wrong: 'once more' is one nod, not the set again)."""
    for j in range(2):
        for i in range(times):
            tilt_head(angle=depth, speed=1.5)
            tilt_head(angle=0.0, speed=1.5)
        wait(seconds=1.0)
