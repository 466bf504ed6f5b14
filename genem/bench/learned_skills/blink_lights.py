def blink_lights(color: str = "green", seconds: float = 2.0):
    """Blink the body LEDs in a colour for a few seconds."""
    set_leds(color=color, pattern="blink", duration=seconds)
