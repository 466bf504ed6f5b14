def o_slow_1m_then_speed_up():
    """A slow first metre, then two faster half metres, speeding up again for the last one."""
    move_forward(distance=1.0, speed=0.3)
    move_forward(distance=0.5, speed=0.5)
    move_forward(distance=0.5, speed=0.8)
