def p_back_a_foot_pause_forward_a_yard():
    """The same with translate steps."""
    translate(forward=-0.305, speed=0.3)
    wait(seconds=3.0)
    translate(forward=0.914, speed=0.4)
