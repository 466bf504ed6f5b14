def t_turn_left_eyes_fixed_ahead():
    """Pan the head right first, then turn the base to catch up, in 10 deg steps."""
    for i in range(1, 10):
        pan_head(angle=-i * 0.17453, speed=2.0)
        rotate(angle=0.17453, speed=1.5)
