def i_pulse_purple_until_half_turn_clockwise():
    """Purple pulse on, a half turn to the right, light off."""
    set_light(color="purple", pattern="pulse")
    rotate(angle=-math.pi, speed=1.0)
    lights_off()
