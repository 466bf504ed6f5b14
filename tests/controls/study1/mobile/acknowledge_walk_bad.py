"""Control (wrong): it nods when the person crosses in front, but never looks at them: eyes straight ahead."""


def acknowledge_walk(depth: float = 0.3, ahead: float = 0.2):
    """Wait until the person is straight ahead, nod, and keep looking ahead."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    for i in range(100):
        p = nearest_person()
        if p is None or abs(p.bearing) < ahead:
            break
        wait(seconds=0.1)
    tilt_head(angle=depth, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    wait(seconds=3.0)
