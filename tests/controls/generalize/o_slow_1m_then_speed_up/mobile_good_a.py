def o_slow_1m_then_speed_up():
    """The first metre at 0.2 m/s, the second at 0.6 m/s."""
    move_forward(distance=1.0, speed=0.2)
    move_forward(distance=1.0, speed=0.6)
