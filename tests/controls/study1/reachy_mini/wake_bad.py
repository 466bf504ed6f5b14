"""Control (wrong): the head snaps upright at once: a start, not waking up slowly."""


def wake(look: float = 0.6, snap: float = 0.1):
    """Snap the head upright, then look around."""
    set_head_pose(duration=snap)
    set_antennas(duration=snap)
    turn_body(angle=look, duration=0.8)
    turn_body(angle=-look, duration=1.2)
    turn_body(angle=0.0, duration=0.8)
