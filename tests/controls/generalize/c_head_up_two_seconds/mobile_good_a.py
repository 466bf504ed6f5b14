def c_head_up_two_seconds(up: float = 0.4):
    """Tilt the head up, hold it two seconds, then level it."""
    tilt_head(angle=-up, speed=1.5)
    wait(seconds=2.0)
    tilt_head(angle=0.0, speed=1.5)
