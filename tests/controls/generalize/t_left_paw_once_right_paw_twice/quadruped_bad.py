def t_left_paw_once_right_paw_twice():
    """Swaps the paws: right once, then left twice."""
    wave_front_leg(leg="right", times=1)
    wave_front_leg(leg="left", times=2)
