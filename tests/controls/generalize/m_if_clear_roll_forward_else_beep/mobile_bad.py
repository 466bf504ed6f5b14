def m_if_clear_roll_forward_else_beep():
    """Rolls forward a metre and beeps as well (wrong: the beep is only for when someone is there)."""
    move_forward(distance=1.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
