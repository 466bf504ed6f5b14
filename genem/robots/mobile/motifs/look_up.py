def look_up(degrees: float = 25.0, seconds: float = 1.5, speed: float = 1.5):
    """Look up: raise the head to look at something above, hold, then level again.

    degrees: 5..34 deg
    seconds: 0.0..10.0 s
    speed: 0.3..3.0 rad/s
    """
    tilt_head(angle=-math.radians(degrees), speed=speed)
    wait(seconds=seconds)
    tilt_head(angle=0.0, speed=speed)
