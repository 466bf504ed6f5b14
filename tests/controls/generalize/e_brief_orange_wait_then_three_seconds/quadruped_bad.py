def e_brief_orange_wait_then_three_seconds():
    """A flash, a one-second wait, then the glow (wrong: not five seconds)."""
    set_leds(color="orange")
    wait(seconds=0.3)
    leds_off()
    wait(seconds=1.0)
    set_leds(color="orange")
    wait(seconds=3.0)
    leds_off()
