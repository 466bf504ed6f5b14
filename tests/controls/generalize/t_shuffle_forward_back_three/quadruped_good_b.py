def t_shuffle_forward_back_three():
    """Shuffles with translate at a gentle speed."""
    for i in range(3):
        translate(forward=0.18, speed=0.25)
        translate(forward=-0.18, speed=0.25)
