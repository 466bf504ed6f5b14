def p_tenth_turn_right_then_full_circle_left():
    """36 deg right, then 360 deg left."""
    rotate(angle=-2 * math.pi / 10)
    rotate(angle=2 * math.pi)
