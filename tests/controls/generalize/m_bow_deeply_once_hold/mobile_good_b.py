def m_bow_deeply_once_hold():
    """A quicker deep dip to 0.5 rad, a hold of a bit over a second, then straight."""
    tilt_head(angle=0.5)
    wait(seconds=1.2)
    tilt_head(angle=0.0)
