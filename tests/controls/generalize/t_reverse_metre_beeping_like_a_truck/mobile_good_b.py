def t_reverse_metre_beeping_like_a_truck():
    """Eight slower 12.5 cm legs, a beep every half second."""
    for i in range(8):
        play_sound(sound="beep")
        move_forward(distance=-0.125, speed=0.25)
