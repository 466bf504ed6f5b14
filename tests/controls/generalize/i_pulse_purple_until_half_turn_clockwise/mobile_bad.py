def i_pulse_purple_until_half_turn_clockwise():
    """Pulses purple but turns anticlockwise (wrong direction)."""
    set_light(color="purple", pattern="pulse")
    rotate(angle=math.pi, speed=1.0)
    lights_off()
