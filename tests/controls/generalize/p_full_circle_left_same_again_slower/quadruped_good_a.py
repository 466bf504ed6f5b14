def p_full_circle_left_same_again_slower():
    """A full circle left at 1.2 rad/s, then again at 0.6 rad/s."""
    rotate(angle=2 * math.pi, speed=1.2)
    rotate(angle=2 * math.pi, speed=0.6)
