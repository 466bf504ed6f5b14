"""Control (correct): a plain wake-up: the head rises over two seconds, then looks left and right."""


def wake(rise: float = 2.0, look: float = 0.5):
    """Raise the head from its sleeping pose over `rise` seconds, unfold the antennas, look around with the head."""
    set_head_pose(duration=rise)
    set_antennas(duration=1.0)
    pan_head(angle=look, duration=0.6)
    pan_head(angle=-look, duration=1.0)
    pan_head(angle=0.0, duration=0.6)
