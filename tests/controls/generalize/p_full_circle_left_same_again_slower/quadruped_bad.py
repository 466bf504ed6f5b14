def p_full_circle_left_same_again_slower():
    """The second circle is faster, not slower."""
    rotate(angle=2 * math.pi, speed=0.5)
    rotate(angle=2 * math.pi, speed=1.0)
