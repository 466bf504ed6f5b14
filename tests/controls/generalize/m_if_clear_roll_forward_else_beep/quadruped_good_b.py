def m_if_clear_roll_forward_else_beep():
    """Waits a moment to be sure nobody is coming, then steps one metre forward with translate."""
    p = wait_for_person(max_distance=2.0, timeout=1.0)
    if p is None:
        translate(forward=1.0, speed=0.5)
    else:
        play_sound(sound="beep")
        wait(seconds=1.0)
