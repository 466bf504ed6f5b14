def j_metre_half_pivot_ninety_green_pulse():
    """Walk 1.5 m, green pulse on, quarter turn left, LEDs off."""
    walk(distance=1.5)
    set_leds(color="green", pattern="pulse")
    rotate(angle=math.pi / 2, speed=0.8)
    leds_off()
