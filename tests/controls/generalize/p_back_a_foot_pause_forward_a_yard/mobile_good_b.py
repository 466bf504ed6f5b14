def p_back_a_foot_pause_forward_a_yard():
    """Slow reverse, a 3 s wait, then the yard in two halves."""
    move_forward(distance=-0.305, speed=0.2)
    wait(seconds=3.0)
    move_forward(distance=0.457)
    move_forward(distance=0.457)
