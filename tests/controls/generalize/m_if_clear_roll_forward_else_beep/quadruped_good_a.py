def m_if_clear_roll_forward_else_beep():
    """Nobody ahead, so it walks one metre forward."""
    p = nearest_person()
    if p is None:
        walk(distance=1.0)
    else:
        play_sound(sound="beep")
