def p_full_circle_left_same_again_slower():
    """Two full circles at the same speed: not slower."""
    rotate(angle=2 * math.pi)
    rotate(angle=2 * math.pi)
