def p_tenth_turn_right_then_full_circle_left():
    """Does the full circle first and the tenth of a turn last."""
    rotate(angle=2 * math.pi)
    rotate(angle=-2 * math.pi / 10)
