def t_slow_metre_then_chime():
    """Two half-metre legs at 0.15 m/s, a short pause, then the chime."""
    move_forward(distance=0.5, speed=0.15)
    move_forward(distance=0.5, speed=0.15)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=1.0)
