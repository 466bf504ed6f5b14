def t_slow_metre_then_chime():
    """Step forward with translate at 0.18 m/s, then the chime."""
    translate(forward=1.0, speed=0.18)
    wait(seconds=0.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
