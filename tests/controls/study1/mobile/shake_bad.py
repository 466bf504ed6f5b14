"""Control (wrong): the head only ever turns to one side and back: a glance, not a shake."""


def shake(angle: float = 0.6, times: int = 2):
    """Turn the head to the left and back to centre, twice."""
    for i in range(times):
        pan_head(angle=angle, speed=2.0)
        pan_head(angle=0.0, speed=2.0)
