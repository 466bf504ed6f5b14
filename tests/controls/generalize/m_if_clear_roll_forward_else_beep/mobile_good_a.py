def m_if_clear_roll_forward_else_beep():
    """Checks for someone ahead; nobody there, so one metre forward."""
    p = nearest_person()
    if p is not None and p.distance < 2.5 and abs(p.bearing) < 0.6:
        play_sound(sound="beep")
    else:
        move_forward(distance=1.0)
