def forward_one_and_a_half_metres_lights_off(step: float = 0.75, speed: float = 0.3):
    """Make sure the LEDs are off, then step forward twice by `step`."""
    leds_off()
    for i in range(2):
        translate(forward=step, left=0.0, speed=speed)
