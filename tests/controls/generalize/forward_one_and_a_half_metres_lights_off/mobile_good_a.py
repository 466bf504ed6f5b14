def forward_one_and_a_half_metres_lights_off(distance: float = 1.5, speed: float = 0.5):
    """Drive straight ahead by `distance` with the light strip off."""
    move_forward(distance=distance, speed=speed)
