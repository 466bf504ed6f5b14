def t_reverse_metre_beeping_like_a_truck():
    """Backward steps with translate, a beep every half second."""
    for i in range(5):
        play_sound(sound="beep")
        translate(forward=-0.2, speed=0.4)
