def t_left_paw_once_right_paw_twice():
    """Raising and lowering the paws by hand."""
    raise_front_leg(leg="left", height=0.25)
    lower_front_leg(leg="left")
    for i in range(2):
        raise_front_leg(leg="right", height=0.2)
        lower_front_leg(leg="right")
