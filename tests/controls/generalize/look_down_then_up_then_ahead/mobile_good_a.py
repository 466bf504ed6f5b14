def look_down_then_up_then_ahead(down: float = 0.5, up: float = 0.5, hold: float = 0.5):
    """Tilt the head down to the floor, then up to the ceiling, then back to level."""
    tilt_head(angle=down, speed=1.5)
    wait(seconds=hold)
    tilt_head(angle=-up, speed=1.5)
    wait(seconds=hold)
    look_forward(speed=1.5)
