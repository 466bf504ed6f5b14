"""Control (correct): a single, clear nod of the head."""


def nod(depth: float = 0.35, speed: float = 1.5):
    """Nod once: tilt the head down by `depth` and bring it straight back up to level."""
    tilt_head(angle=depth, speed=speed)
    tilt_head(angle=0.0, speed=speed)
