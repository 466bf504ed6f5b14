def o_slow_1m_then_speed_up():
    """Drives the two metres in one go at one speed (wrong: no slow start, no speeding up)."""
    move_forward(distance=2.0)
