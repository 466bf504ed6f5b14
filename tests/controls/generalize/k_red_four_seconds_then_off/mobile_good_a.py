def k_red_four_seconds_then_off():
    """A red light with a 4 s duration, which then goes off by itself."""
    set_light(color="red", duration=4.0)
    wait(seconds=4.5)
