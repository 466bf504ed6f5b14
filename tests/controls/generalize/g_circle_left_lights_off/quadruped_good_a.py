def g_circle_left_lights_off(diameter: float = 1.0, sides: int = 12):
    """A twelve-sided polygon round a circle a metre across, turning left at each corner, LEDs off."""
    leds_off()
    step = 2 * math.pi / sides
    chord = diameter * math.sin(step / 2)
    rotate(angle=step / 2)
    for i in range(sides):
        walk(distance=chord, speed=0.3)
        if i < sides - 1:
            rotate(angle=step)
