def i_pulse_purple_until_half_turn_clockwise():
    """Purple pulse on, a half turn to the right, LEDs off."""
    set_leds(color="purple", pattern="pulse")
    rotate(angle=-math.pi)
    leds_off()
