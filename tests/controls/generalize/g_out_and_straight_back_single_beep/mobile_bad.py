def g_out_and_straight_back_single_beep():
    """Drives out, then turns round and drives back (wrong: it was to back up without turning)."""
    move_forward(distance=1.2)
    navigate_to(x=0.0, y=0.0)
    play_sound(sound="beep")
