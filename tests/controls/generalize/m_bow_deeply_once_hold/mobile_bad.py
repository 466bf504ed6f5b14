def m_bow_deeply_once_hold():
    """An ordinary shallow nod held for a second (wrong: not deep)."""
    tilt_head(angle=0.25)
    wait(seconds=1.0)
    tilt_head(angle=0.0)
