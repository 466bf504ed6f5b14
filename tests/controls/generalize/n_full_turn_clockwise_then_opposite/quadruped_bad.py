def n_full_turn_clockwise_then_opposite():
    """Turns anticlockwise first, then clockwise (wrong way round)."""
    rotate(angle=2 * math.pi)
    rotate(angle=-2 * math.pi)
