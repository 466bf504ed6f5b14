def g_square_sixty_right_blinking_orange(side: float = 0.6):
    """Blink orange, four sides with a right turn after each, light off."""
    set_light(color="orange", pattern="blink")
    for i in range(4):
        move_forward(distance=side)
        rotate(angle=-math.pi / 2)
    lights_off()
