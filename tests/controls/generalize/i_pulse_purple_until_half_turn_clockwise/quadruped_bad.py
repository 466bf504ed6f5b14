def i_pulse_purple_until_half_turn_clockwise():
    """A steady purple glow instead of a pulse (wrong pattern)."""
    set_leds(color="purple")
    rotate(angle=-math.pi)
    leds_off()
