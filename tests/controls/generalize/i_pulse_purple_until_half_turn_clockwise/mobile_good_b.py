def i_pulse_purple_until_half_turn_clockwise():
    """A dimmer purple pulse, a second's wait, a slow half turn right in two steps, then off."""
    set_light(color="purple", pattern="pulse", brightness=0.7)
    wait(seconds=1.0)
    rotate(angle=-math.pi / 2, speed=0.6)
    rotate(angle=-math.pi / 2, speed=0.6)
    lights_off()
