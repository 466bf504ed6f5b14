def c_green_two_seconds_a_couple():
    """One green glow (wrong: a single four-second glow, not two of two seconds)."""
    set_leds(color="green", pattern="solid", duration=4.0)
    wait(seconds=4.2)
