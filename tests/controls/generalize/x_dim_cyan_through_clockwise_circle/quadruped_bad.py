def x_dim_cyan_through_clockwise_circle():
    """Turns anticlockwise."""
    set_leds(color="cyan", brightness=0.33)
    rotate(angle=2 * math.pi)
    leds_off()
