def forward_one_and_a_half_metres_lights_off(target_x: float = 1.5, speed: float = 0.35):
    """Make sure the light is off, look ahead and drive to the point 1.5 m in front."""
    lights_off()
    look_forward(speed=1.0)
    navigate_to(x=target_x, y=0.0, speed=speed)
