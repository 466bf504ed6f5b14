def purple_for_five_seconds_then_off(seconds: float = 5.0, brightness: float = 0.7):
    """Purple on, wait `seconds`, then the light off explicitly."""
    set_light(color="purple", pattern="solid", brightness=brightness)
    wait(seconds=seconds)
    lights_off()
    wait(seconds=0.5)
