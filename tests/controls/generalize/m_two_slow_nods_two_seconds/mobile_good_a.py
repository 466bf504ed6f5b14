def m_two_slow_nods_two_seconds():
    """Two nods at a slow, even head speed: a second down and a second up."""
    for i in range(2):
        tilt_head(angle=0.3, speed=0.3)
        tilt_head(angle=0.0, speed=0.3)
