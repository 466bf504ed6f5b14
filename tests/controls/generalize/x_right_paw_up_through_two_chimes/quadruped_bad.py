def x_right_paw_up_through_two_chimes():
    """Raises the left paw instead."""
    raise_front_leg(leg="left")
    play_sound(sound="chime")
    wait(seconds=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
    lower_front_leg(leg="left")
