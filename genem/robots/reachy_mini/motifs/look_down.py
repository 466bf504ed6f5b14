def look_down(degrees: float = 30.0, seconds: float = 1.5):
    """Look down: lower the head to look at the table or something low, hold, then level again.

    degrees: 5..40 deg
    seconds: 0.0..10.0 s
    """
    tilt_head(angle=math.radians(degrees), duration=0.5)
    wait(seconds=seconds)
    tilt_head(angle=0.0, duration=0.5)
