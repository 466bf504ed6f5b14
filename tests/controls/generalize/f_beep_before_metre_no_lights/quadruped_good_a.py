def f_beep_before_metre_no_lights():
    """Beep, a moment, then one metre, lights off throughout."""
    play_sound(sound="beep")
    wait(seconds=0.5)
    walk(distance=1.0)
