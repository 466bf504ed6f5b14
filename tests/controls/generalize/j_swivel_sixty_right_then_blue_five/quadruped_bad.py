def j_swivel_sixty_right_then_blue_five():
    """Flashes blue five times while still turning (wrong order: only once the turn is over)."""
    set_leds(color="blue", pattern="blink", duration=2.5)
    rotate(angle=-math.pi / 3, speed=0.4)
    wait(seconds=1.0)
