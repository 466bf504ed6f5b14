def f_right_45_beep_do_again():
    """One turn and one beep (wrong: it does not do it again)."""
    rotate(angle=-math.pi / 4)
    play_sound(sound="beep")
    wait(seconds=0.4)
