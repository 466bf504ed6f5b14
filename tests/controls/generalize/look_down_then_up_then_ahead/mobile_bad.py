def look_down_then_up_then_ahead(down: float = 0.5, up: float = 0.5):
    """Look at the floor, then the ceiling (the tilt signs swapped: + is taken as up)."""
    tilt_head(angle=-down, speed=1.5)
    wait(seconds=0.5)
    tilt_head(angle=up, speed=1.5)
    wait(seconds=0.5)
    look_forward(speed=1.5)
