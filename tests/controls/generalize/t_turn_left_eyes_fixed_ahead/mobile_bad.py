def t_turn_left_eyes_fixed_ahead():
    """Turns without keeping the eyes on the spot, then looks back at it."""
    rotate(angle=math.pi / 2)
    pan_head(angle=-math.pi / 2)
