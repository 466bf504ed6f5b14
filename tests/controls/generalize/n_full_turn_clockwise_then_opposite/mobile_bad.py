def n_full_turn_clockwise_then_opposite():
    """Spins clockwise twice (wrong: the second turn goes the other way)."""
    rotate(angle=-2 * math.pi)
    rotate(angle=-2 * math.pi)
