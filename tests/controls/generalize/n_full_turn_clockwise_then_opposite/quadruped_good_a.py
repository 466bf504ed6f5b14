def n_full_turn_clockwise_then_opposite():
    """One full turn to the right, then one full turn back to the left."""
    rotate(angle=-2 * math.pi)
    rotate(angle=2 * math.pi)
