def forward_one_and_a_half_metres_lights_off(distance: float = 1.5, speed: float = 0.5):
    """Drive ahead by `distance` with a headlight on to show that it is moving."""
    set_light(color="white", pattern="solid", brightness=0.6)
    move_forward(distance=distance, speed=speed)
    lights_off()
