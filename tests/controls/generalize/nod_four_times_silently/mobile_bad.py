def nod_four_times_silently(times: int = 4, depth: float = 0.3):
    """Nod four times, saying yes with each nod."""
    for i in range(times):
        say(text="Yes.", wait=False)
        tilt_head(angle=depth, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
