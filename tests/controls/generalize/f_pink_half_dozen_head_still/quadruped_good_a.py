def f_pink_half_dozen_head_still():
    """Blink pink for three seconds: six flashes at 2 Hz, head still."""
    set_leds(color="pink", pattern="blink", duration=3.0)
    wait(seconds=3.2)
