def r_two_left_spins_beep_each_dark():
    """Two full left turns, each followed by a beep; no light is used."""
    rotate(angle=6.2831)
    play_sound(sound="beep")
    rotate(angle=6.2831)
    play_sound(sound="beep")
    wait(seconds=0.3)
