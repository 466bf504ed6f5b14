def g_out_and_straight_back_single_beep():
    """Forward 1.2 m, walk backwards 1.2 m, then one beep."""
    walk(distance=1.2)
    walk(distance=-1.2)
    play_sound(sound="beep")
