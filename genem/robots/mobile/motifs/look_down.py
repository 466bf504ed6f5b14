def look_down(degrees: float = 30.0, seconds: float = 1.5, speed: float = 1.5):
    """Look down: lower the head to look at the floor or something low, hold, then level again.

    degrees: 5..45 deg
    seconds: 0.0..10.0 s
    speed: 0.3..3.0 rad/s
    """
    tilt_head(angle=math.radians(degrees), speed=speed)
    wait(seconds=seconds)
    tilt_head(angle=0.0, speed=speed)
