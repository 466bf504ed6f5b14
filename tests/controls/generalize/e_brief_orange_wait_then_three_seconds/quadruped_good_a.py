def e_brief_orange_wait_then_three_seconds():
    """A short flash, five seconds dark, three seconds steady."""
    set_leds(color="orange")
    wait(seconds=0.3)
    leds_off()
    wait(seconds=5.0)
    set_leds(color="orange")
    wait(seconds=3.0)
    leds_off()
