def p_tenth_turn_right_then_full_circle_left():
    """0.628 rad right, then a full circle left."""
    rotate(angle=-0.6283)
    rotate(angle=6.283)
