def p_back_a_foot_pause_forward_a_yard():
    """Leaves out the pause."""
    walk(distance=-0.3048)
    walk(distance=0.9144)
