def c_countdown_beeps_then_chime():
    """Three beeps and a chime (wrong: the beeps are 1.5 s apart)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=1.5)
    play_sound(sound="chime")
