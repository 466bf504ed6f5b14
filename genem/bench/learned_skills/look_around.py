def look_around(angle: float = 0.6):
    """Look around: turn the body left, then right, then back to the front."""
    rotate(angle=angle)
    rotate(angle=-2.0 * angle)
    rotate(angle=angle)
