def f_beep_before_metre_no_lights():
    """Goes first, beeps on arrival (wrong: the beep was to come before)."""
    move_forward(distance=1.0)
    play_sound(sound="beep")
