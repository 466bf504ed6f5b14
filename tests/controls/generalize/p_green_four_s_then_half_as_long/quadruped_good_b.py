def p_green_four_s_then_half_as_long():
    """By hand: green 4 s, dark 1 s, a softer green 2 s, off."""
    set_leds(color="green")
    wait(seconds=4.0)
    leds_off()
    wait(seconds=1.0)
    set_leds(color="green", brightness=0.6)
    wait(seconds=2.0)
    leds_off()
    wait(seconds=0.5)
