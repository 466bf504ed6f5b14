"""Control (wrong): nods at the start and then stares straight ahead, never following the person."""


def acknowledge_walk(depth: float = 0.3, hold: float = 6.0):
    """Nod once and keep looking ahead."""
    wait_for_person(max_distance=5.0, timeout=5.0)
    tilt_head(angle=depth, duration=0.3)
    tilt_head(angle=0.0, duration=0.3)
    wait(seconds=hold)
