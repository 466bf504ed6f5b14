def t_slow_metre_then_chime():
    """Walk one metre at 0.2 m/s, then a chime."""
    walk(distance=1.0, speed=0.2)
    play_sound(sound="chime")
    wait(seconds=0.8)
