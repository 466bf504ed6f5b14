def e_brief_orange_wait_then_three_seconds():
    """A short flash, five seconds dark, three seconds steady."""
    set_light(color="orange")
    wait(seconds=0.3)
    lights_off()
    wait(seconds=5.0)
    set_light(color="orange")
    wait(seconds=3.0)
    lights_off()
