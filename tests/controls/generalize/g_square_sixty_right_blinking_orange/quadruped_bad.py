def g_square_sixty_right_blinking_orange(side: float = 0.6):
    """A steady orange glow (wrong: not blinking)."""
    set_leds(color="orange")
    for i in range(4):
        walk(distance=side)
        rotate(angle=-math.pi / 2)
    leds_off()
