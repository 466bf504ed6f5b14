"""Control (wrong): the head tilts down and stays down: a bow, not a nod."""


def nod(depth: float = 0.35, hold: float = 2.0):
    """Pitch the head down and keep it there."""
    tilt_head(angle=depth, duration=0.4)
    wait(seconds=hold)
