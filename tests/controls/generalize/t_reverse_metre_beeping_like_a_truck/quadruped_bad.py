def t_reverse_metre_beeping_like_a_truck():
    """Walks forward instead of backwards."""
    for i in range(4):
        play_sound(sound="beep")
        walk(distance=0.25, speed=0.5)
