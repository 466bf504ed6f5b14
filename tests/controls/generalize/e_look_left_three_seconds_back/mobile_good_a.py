def e_look_left_three_seconds_back(hold: float = 3.0):
    """Head to the left, held, then straight ahead."""
    pan_head(angle=0.9, speed=1.5)
    wait(seconds=hold)
    look_forward(speed=1.5)
