def t_reverse_metre_beeping_like_a_truck():
    """Reverses first and beeps only after stopping."""
    move_forward(distance=-1.0)
    for i in range(4):
        play_sound(sound="beep")
        wait(seconds=0.5)
