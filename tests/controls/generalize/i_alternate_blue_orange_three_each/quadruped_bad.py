def i_alternate_blue_orange_three_each():
    """Only two of each colour (wrong count)."""
    for i in range(2):
        set_leds(color="blue")
        wait(seconds=1.0)
        set_leds(color="orange")
        wait(seconds=1.0)
    leds_off()
