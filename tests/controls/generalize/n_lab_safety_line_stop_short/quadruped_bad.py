def n_lab_safety_line_stop_short():
    """Gives its 'can't come' signal first and then walks to the line with nothing after (wrong order)."""
    listen(timeout=5.0)
    play_sound(sound="sad")
    set_leds(color="red", duration=1.0)
    wait(seconds=1.0)
    walk(distance=0.9)
