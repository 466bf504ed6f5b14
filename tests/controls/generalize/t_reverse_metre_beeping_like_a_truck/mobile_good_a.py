def t_reverse_metre_beeping_like_a_truck():
    """Four 25 cm reverse legs of 0.5 s, a beep at the start of each."""
    for i in range(4):
        play_sound(sound="beep")
        move_forward(distance=-0.25, speed=0.5)
