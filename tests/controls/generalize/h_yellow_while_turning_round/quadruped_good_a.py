def h_yellow_while_turning_round():
    """Yellow LEDs on, turn round to the left, LEDs off."""
    set_leds(color="yellow")
    rotate(angle=math.pi)
    leds_off()
