def x_right_paw_up_through_two_chimes():
    """A lower lift, a pause before each chime."""
    raise_front_leg(leg="right", height=0.18)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=0.9)
    play_sound(sound="chime")
    wait(seconds=0.9)
    lower_front_leg(leg="right")
    wait(seconds=0.2)
