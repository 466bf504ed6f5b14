def purple_for_five_seconds_then_off(seconds: float = 5.0):
    """Purple on for `seconds` (but it is never switched off)."""
    set_light(color="purple", pattern="solid", brightness=1.0)
    wait(seconds=seconds)
