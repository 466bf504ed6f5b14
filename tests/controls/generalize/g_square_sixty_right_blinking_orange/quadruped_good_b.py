def g_square_sixty_right_blinking_orange():
    """Walk corner to corner round a square on the right-hand side, blinking orange."""
    set_leds(color="orange", pattern="blink", brightness=0.8)
    for x, y in [(0.6, 0.0), (0.6, -0.6), (0.0, -0.6), (0.0, 0.0)]:
        navigate_to(x=x, y=y, speed=0.3)
    leds_off()
