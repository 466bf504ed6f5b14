def i_alternate_blue_orange_three_each():
    """Pulsing blue and orange in turn, three of each, with the LEDs off at the end."""
    for color in ["blue", "orange", "blue", "orange", "blue", "orange"]:
        set_leds(color=color, pattern="pulse")
        wait(seconds=0.8)
    leds_off()
