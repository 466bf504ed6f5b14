def p_blue_quarter_then_brighter():
    """Blue LEDs at 0.3, then 0.9."""
    set_leds(color="blue", brightness=0.3)
    wait(seconds=2.0)
    set_leds(color="blue", brightness=0.9)
    wait(seconds=2.0)
    leds_off()
