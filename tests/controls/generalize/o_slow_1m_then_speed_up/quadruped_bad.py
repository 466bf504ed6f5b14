def o_slow_1m_then_speed_up():
    """Gets it the wrong way round: fast first, then slow (wrong: it should speed up)."""
    walk(distance=1.0, speed=0.8)
    walk(distance=1.0, speed=0.3)
