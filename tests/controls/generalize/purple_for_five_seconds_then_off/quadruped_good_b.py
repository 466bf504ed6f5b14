def purple_for_five_seconds_then_off(seconds: float = 5.0, brightness: float = 0.7):
    """Purple on, wait `seconds`, then the light off explicitly."""
    set_leds(color="purple", pattern="solid", brightness=brightness)
    wait(seconds=seconds)
    leds_off()
    wait(seconds=0.5)
