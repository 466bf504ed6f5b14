def p_full_circle_left_same_again_slower():
    """A full circle left at 1 rad/s, then another at 0.5 rad/s."""
    rotate(angle=2 * math.pi, speed=1.0)
    rotate(angle=2 * math.pi, speed=0.5)
