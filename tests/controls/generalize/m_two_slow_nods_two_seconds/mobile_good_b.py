def m_two_slow_nods_two_seconds():
    """Two deeper nods, each with a short pause at the bottom, and a rest between them."""
    tilt_head(angle=0.4, speed=0.5)
    wait(seconds=0.4)
    tilt_head(angle=0.0, speed=0.5)
    wait(seconds=0.6)
    tilt_head(angle=0.4, speed=0.5)
    wait(seconds=0.4)
    look_forward(speed=0.5)
