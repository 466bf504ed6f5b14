def q_celebrate_in_green_silently():
    """A running green wave on the LEDs and a paw waved three times."""
    set_leds(color="green", pattern="wave", duration=4.0)
    wave_front_leg(leg="right", times=3)
