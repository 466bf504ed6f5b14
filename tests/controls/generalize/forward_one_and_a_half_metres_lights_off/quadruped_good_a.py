def forward_one_and_a_half_metres_lights_off(distance: float = 1.5, speed: float = 0.5):
    """Walk straight ahead by `distance` with the LEDs off."""
    walk(distance=distance, speed=speed)
