def c_head_up_two_seconds(angle: float = 0.4):
    """Tilt the head for two seconds and back (wrong: down, not up)."""
    tilt_head(angle=angle, speed=1.5)
    wait(seconds=2.0)
    tilt_head(angle=0.0, speed=1.5)
