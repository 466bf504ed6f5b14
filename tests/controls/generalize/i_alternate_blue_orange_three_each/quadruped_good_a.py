def i_alternate_blue_orange_three_each():
    """Alternate the LEDs blue and orange, a second each, three of each, then off."""
    for i in range(3):
        set_leds(color="blue")
        wait(seconds=1.0)
        set_leds(color="orange")
        wait(seconds=1.0)
    leds_off()
