def b_there_and_back(distance: float = 2.0):
    """Drive out and reverse back (wrong: it never turns around)."""
    move_forward(distance=distance, speed=0.5)
    move_forward(distance=-distance, speed=0.5)
