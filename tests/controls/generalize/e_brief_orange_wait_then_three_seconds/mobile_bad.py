def e_brief_orange_wait_then_three_seconds():
    """A flash, a one-second wait, then the glow (wrong: not five seconds)."""
    set_light(color="orange")
    wait(seconds=0.3)
    lights_off()
    wait(seconds=1.0)
    set_light(color="orange")
    wait(seconds=3.0)
    lights_off()
