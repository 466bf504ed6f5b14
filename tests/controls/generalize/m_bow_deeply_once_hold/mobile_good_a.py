def m_bow_deeply_once_hold():
    """Head down to 0.7 rad, held for a second, then level again."""
    tilt_head(angle=0.7, speed=1.0)
    wait(seconds=1.0)
    look_forward(speed=1.0)
