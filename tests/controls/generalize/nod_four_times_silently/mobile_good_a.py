def nod_four_times_silently(times: int = 4, depth: float = 0.3, speed: float = 1.5):
    """Tilt the head down and back up `times` times, without a sound."""
    for i in range(times):
        tilt_head(angle=depth, speed=speed)
        tilt_head(angle=0.0, speed=speed)
