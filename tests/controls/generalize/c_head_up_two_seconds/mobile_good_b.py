def c_head_up_two_seconds(up: float = 0.25, hold: float = 1.8):
    """A slower, smaller look up, held, then look_forward to come back level."""
    tilt_head(angle=-up, speed=0.8)
    wait(seconds=hold)
    look_forward(speed=0.8)
