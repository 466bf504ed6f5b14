def g_out_and_straight_back_single_beep():
    """Beeps before setting off and again at the end (wrong: one beep, once back)."""
    play_sound(sound="beep")
    walk(distance=1.2)
    walk(distance=-1.2)
    play_sound(sound="beep")
