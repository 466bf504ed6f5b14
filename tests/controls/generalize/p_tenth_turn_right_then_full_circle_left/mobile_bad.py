def p_tenth_turn_right_then_full_circle_left():
    """Reads a tenth of a turn as 10 degrees."""
    rotate(angle=-math.radians(10))
    rotate(angle=2 * math.pi)
