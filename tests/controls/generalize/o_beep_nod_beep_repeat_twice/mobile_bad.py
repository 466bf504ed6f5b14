def o_beep_nod_beep_repeat_twice():
    """Does beep, nod, beep only once (wrong: the whole thing is to be repeated)."""
    play_sound(sound="beep")
    wait(seconds=0.4)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
