def r_raise_left_paw_two_seconds_beep():
    """A higher lift held a little under two seconds, a pause once it is down, then the beep."""
    raise_front_leg(leg="left", height=0.3)
    wait(seconds=1.8)
    lower_front_leg(leg="left")
    wait(seconds=0.4)
    play_sound(sound="beep")
    wait(seconds=0.3)
