def j_swivel_sixty_right_then_blue_five():
    """Swivels 60 degrees to the left (wrong direction), then five blue blinks."""
    rotate(angle=math.radians(60), speed=1.0)
    set_light(color="blue", pattern="blink", duration=2.5)
    wait(seconds=3.0)
