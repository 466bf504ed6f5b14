def g_square_sixty_right_blinking_orange(side: float = 0.6):
    """Blink orange, four sides with a right turn after each, LEDs off."""
    set_leds(color="orange", pattern="blink")
    for i in range(4):
        walk(distance=side)
        rotate(angle=-math.pi / 2)
    leds_off()
