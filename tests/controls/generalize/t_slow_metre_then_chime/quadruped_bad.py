def t_slow_metre_then_chime():
    """Chimes as it sets off rather than on arrival (wrong time)."""
    play_sound(sound="chime")
    walk(distance=1.0, speed=0.2)
