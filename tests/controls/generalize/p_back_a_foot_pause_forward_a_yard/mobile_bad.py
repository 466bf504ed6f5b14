def p_back_a_foot_pause_forward_a_yard():
    """Ends a yard ahead of its start rather than moving a yard from where it backed to."""
    move_forward(distance=-0.3048)
    wait(seconds=3.0)
    navigate_to(x=0.9144, y=0.0)
