def r_two_left_spins_beep_each_dark():
    """Spins twice to the left and then beeps twice (wrong: not a beep at the end of each spin)."""
    rotate(angle=6.2831)
    rotate(angle=6.2831)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.3)
