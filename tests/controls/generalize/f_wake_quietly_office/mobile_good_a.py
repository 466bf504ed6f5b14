def f_wake_quietly_office():
    """Lift the head slowly, without a sound."""
    tilt_head(angle=0.0, speed=0.6)
