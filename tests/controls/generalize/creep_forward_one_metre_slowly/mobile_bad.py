def creep_forward_one_metre_slowly(distance: float = 1.0):
    """Drive one metre ahead (at the default speed)."""
    move_forward(distance=distance, speed=0.5)
