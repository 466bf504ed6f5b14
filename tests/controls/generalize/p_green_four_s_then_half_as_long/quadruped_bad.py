def p_green_four_s_then_half_as_long():
    """Forgets to go dark in between: one unbroken 6 s glow."""
    set_leds(color="green")
    wait(seconds=4.0)
    set_leds(color="green")
    wait(seconds=2.0)
    leds_off()
    wait(seconds=0.5)
