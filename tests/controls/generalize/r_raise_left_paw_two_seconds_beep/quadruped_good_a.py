def r_raise_left_paw_two_seconds_beep():
    """Raises the left paw, holds it two seconds, puts it down, beeps."""
    raise_front_leg(leg="left")
    wait(seconds=2.0)
    lower_front_leg(leg="left")
    play_sound(sound="beep")
    wait(seconds=0.3)
