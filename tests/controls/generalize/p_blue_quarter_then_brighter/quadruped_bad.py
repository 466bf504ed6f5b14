def p_blue_quarter_then_brighter():
    """Ignores the quarter: full brightness throughout."""
    set_leds(color="blue", brightness=1.0)
    wait(seconds=4.0)
    leds_off()
