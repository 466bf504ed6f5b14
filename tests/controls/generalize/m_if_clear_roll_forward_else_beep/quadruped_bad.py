def m_if_clear_roll_forward_else_beep():
    """The branches the wrong way round: nobody there, yet it stays and beeps."""
    p = nearest_person()
    if p is None:
        play_sound(sound="beep")
        wait(seconds=1.0)
    else:
        walk(distance=1.0)
