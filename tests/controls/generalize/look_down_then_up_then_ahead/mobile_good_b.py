def look_down_then_up_then_ahead(down: float = 0.7, up: float = 0.4, speed: float = 0.8):
    """Slowly look all the way down, pause, sweep up past level to the ceiling, then come back to centre."""
    tilt_head(angle=down, speed=speed)
    wait(seconds=1.0)
    tilt_head(angle=0.0, speed=speed)
    tilt_head(angle=-up, speed=speed)
    wait(seconds=1.0)
    tilt_head(angle=0.0, speed=speed)
    pan_head(angle=0.0, speed=speed)
