def t_slow_metre_then_chime():
    """Drives at the default 0.5 m/s (wrong: too fast)."""
    move_forward(distance=1.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
