def turn_around_left_in_yellow(step_deg: float = 90.0, speed: float = 0.6):
    """A running yellow light, then two quarter turns to the left, slowly; the light stays on."""
    set_light(color="yellow", pattern="wave", brightness=0.8)
    wait(seconds=0.3)
    for i in range(2):
        rotate(angle=math.radians(step_deg), speed=speed)
