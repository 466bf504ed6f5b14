def x_dim_cyan_through_clockwise_circle():
    """Cyan at a third, a full turn to the right, light off."""
    set_light(color="cyan", brightness=0.33)
    rotate(angle=-2 * math.pi)
    lights_off()
