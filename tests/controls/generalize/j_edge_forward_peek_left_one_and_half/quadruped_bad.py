def j_edge_forward_peek_left_one_and_half():
    """Turns the whole base to the left to peek (wrong: without turning its base)."""
    walk(distance=1.25, speed=0.25)
    rotate(angle=0.6)
    wait(seconds=1.0)
    rotate(angle=-0.6)
