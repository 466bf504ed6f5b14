def x_dim_cyan_through_clockwise_circle():
    """Full brightness."""
    set_light(color="cyan")
    rotate(angle=-2 * math.pi)
    lights_off()
