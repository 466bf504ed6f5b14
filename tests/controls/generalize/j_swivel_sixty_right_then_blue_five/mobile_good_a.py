def j_swivel_sixty_right_then_blue_five():
    """60 degrees to the right on the spot, then five blue blinks (2.5 s of a 2 Hz blink)."""
    rotate(angle=-math.radians(60), speed=1.0)
    set_light(color="blue", pattern="blink", duration=2.5)
    wait(seconds=3.0)
