def t_reverse_metre_beeping_like_a_truck():
    """Four 25 cm backward walks, a beep at the start of each."""
    for i in range(4):
        play_sound(sound="beep")
        walk(distance=-0.25, speed=0.5)
