def k_red_four_seconds_then_off():
    """The LEDs red with a 4 s duration."""
    set_leds(color="red", duration=4.0)
    wait(seconds=4.5)
