def m_two_slow_nods_two_seconds():
    """Two nods at the default head speed (wrong: not slow, well under two seconds)."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
