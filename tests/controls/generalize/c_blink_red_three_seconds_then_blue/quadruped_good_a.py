def c_blink_red_three_seconds_then_blue(seconds: float = 3.0):
    """Three seconds of the blink pattern in red, then solid blue."""
    set_leds(color="red", pattern="blink", duration=seconds)
    wait(seconds=seconds)
    set_leds(color="blue", pattern="solid")
    wait(seconds=1.0)
