def o_slow_1m_then_speed_up():
    """Steps the first metre forward slowly with translate, then walks the second at full speed."""
    translate(forward=1.0, speed=0.2)
    walk(distance=1.0, speed=1.0)
