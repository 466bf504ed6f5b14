def p_back_a_foot_pause_forward_a_yard():
    """Walks back a foot, waits 3 s, walks a yard forward."""
    walk(distance=-0.3048)
    wait(seconds=3.0)
    walk(distance=0.9144)
