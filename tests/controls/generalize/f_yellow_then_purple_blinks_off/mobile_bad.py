def f_yellow_then_purple_blinks_off():
    """Purple blinks first, then yellow (wrong: the order is swapped)."""
    set_light(color="purple", pattern="blink", duration=2.0)
    wait(seconds=2.0)
    set_light(color="yellow")
    wait(seconds=2.0)
    lights_off()
