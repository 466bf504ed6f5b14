"""Control (correct): one shake that starts to the right: right, left, centre."""


def shake(angle: float = 0.5, beat: float = 0.35):
    """Turn the head right, then left, then back to centre."""
    pan_head(angle=-angle, duration=beat)
    pan_head(angle=angle, duration=2 * beat)
    pan_head(angle=0.0, duration=beat)
