def p_back_a_foot_pause_forward_a_yard():
    """Back 0.305 m, 3 s pause, forward 0.914 m."""
    move_forward(distance=-0.3048)
    wait(seconds=3.0)
    move_forward(distance=0.9144)
