"""Control (wrong): the head turns to one side and back only: a glance, not a shake."""


def shake(angle: float = 0.5, hold: float = 0.5):
    """Look to the left and back to centre."""
    pan_head(angle=angle, duration=0.4)
    wait(seconds=hold)
    pan_head(angle=0.0, duration=0.4)
