def x_right_paw_up_through_two_chimes():
    """Raise the right paw, two chimes a second apart, lower it."""
    raise_front_leg(leg="right")
    play_sound(sound="chime")
    wait(seconds=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
    lower_front_leg(leg="right")
