def t_left_paw_once_right_paw_twice():
    """One left wave, then two right waves."""
    wave_front_leg(leg="left", times=1)
    wave_front_leg(leg="right", times=2)
