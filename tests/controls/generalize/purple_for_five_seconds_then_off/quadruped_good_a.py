def purple_for_five_seconds_then_off(seconds: float = 5.0):
    """A timed purple light that switches itself off after `seconds`."""
    set_leds(color="purple", pattern="solid", brightness=1.0, duration=seconds)
