def c_blink_red_three_seconds_then_blue():
    """Blink red, then blue (wrong: the red blinking lasts only one second)."""
    set_leds(color="red", pattern="blink", duration=1.0)
    wait(seconds=1.0)
    set_leds(color="blue", pattern="solid")
    wait(seconds=1.0)
