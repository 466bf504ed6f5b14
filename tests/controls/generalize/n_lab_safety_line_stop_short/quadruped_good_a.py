def n_lab_safety_line_stop_short():
    """Hears the call, walks 0.9 m, then the sad sound and a red glow."""
    listen(timeout=5.0)
    walk(distance=0.9)
    play_sound(sound="sad")
    set_leds(color="red", duration=2.0)
    wait(seconds=2.0)
