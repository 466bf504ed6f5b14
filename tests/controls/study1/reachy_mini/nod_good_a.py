"""Control (correct): a single, clear nod of the head."""


def nod(depth: float = 0.35, seconds: float = 0.3):
    """Nod once: pitch the head down by `depth` and bring it straight back up to level."""
    tilt_head(angle=depth, duration=seconds)
    tilt_head(angle=0.0, duration=seconds)
