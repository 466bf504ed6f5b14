def e_let_them_cross_first():
    """Set off at once (wrong: it does not let them cross first)."""
    move_forward(distance=2.0, speed=0.4)
