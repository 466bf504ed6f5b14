def i_half_metre_45_clockwise_half_metre_dark():
    """The right path, but with the LEDs lit white (wrong: no lights)."""
    set_leds(color="white")
    walk(distance=0.5)
    rotate(angle=-math.pi / 4)
    walk(distance=0.5)
    leds_off()
