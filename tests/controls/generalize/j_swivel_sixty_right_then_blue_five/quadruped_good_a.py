def j_swivel_sixty_right_then_blue_five():
    """60 degrees to the right on the spot, then five blue LED blinks."""
    rotate(angle=-math.pi / 3)
    set_leds(color="blue", pattern="blink", duration=2.5)
    wait(seconds=3.0)
