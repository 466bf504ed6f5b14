def nod(times: int = 2, depth: float = 0.3, beat_s: float = 0.25):
    """Nod: agree, say yes, acknowledge (silent head nods, down and back up, the gaze kept where it was).

    times: 1..10
    depth: 0.15..0.65 rad
    beat_s: 0.1..1.5 s
    """
    tilt_head(angle=0.0, duration=beat_s)
    for i in range(times):
        tilt_head(angle=depth, duration=beat_s)
        tilt_head(angle=0.0, duration=beat_s)
