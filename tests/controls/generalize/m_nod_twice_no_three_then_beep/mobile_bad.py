def m_nod_twice_no_three_then_beep():
    """Nods twice, then beeps (wrong: the correction said three times)."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
