def o_slow_1m_then_speed_up():
    """Walks the first metre at 0.25 m/s, the second at 0.7 m/s."""
    walk(distance=1.0, speed=0.25)
    walk(distance=1.0, speed=0.7)
