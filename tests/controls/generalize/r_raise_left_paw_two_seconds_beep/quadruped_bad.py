def r_raise_left_paw_two_seconds_beep():
    """Raises the right paw instead of the left (wrong paw), holds it, puts it down, beeps."""
    raise_front_leg(leg="right")
    wait(seconds=2.0)
    lower_front_leg(leg="right")
    play_sound(sound="beep")
    wait(seconds=0.3)
