def g_out_and_straight_back_single_beep():
    """Forward 1.2 m, reverse 1.2 m, then one beep."""
    move_forward(distance=1.2)
    move_forward(distance=-1.2)
    play_sound(sound="beep")
