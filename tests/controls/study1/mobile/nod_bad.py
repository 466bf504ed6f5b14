"""Control (wrong): the head tilts down and stays down: a bow, not a nod."""


def nod(depth: float = 0.35, hold: float = 2.0):
    """Tilt the head down and keep it there."""
    tilt_head(angle=depth, speed=1.5)
    wait(seconds=hold)
