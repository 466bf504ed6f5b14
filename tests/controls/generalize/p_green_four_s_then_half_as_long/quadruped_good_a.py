def p_green_four_s_then_half_as_long():
    """Timed LED glows of 4 s and 2 s a second apart."""
    set_leds(color="green", duration=4.0)
    wait(seconds=5.0)
    set_leds(color="green", duration=2.0)
    wait(seconds=2.5)
