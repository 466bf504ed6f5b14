def t_turn_left_eyes_fixed_ahead():
    """Turn in 15 deg steps, panning the head back right after each."""
    for i in range(1, 7):
        rotate(angle=math.pi / 12)
        pan_head(angle=-i * math.pi / 12)
