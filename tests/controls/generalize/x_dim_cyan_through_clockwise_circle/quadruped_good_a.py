def x_dim_cyan_through_clockwise_circle():
    """Cyan at a third, a full turn to the right, LEDs off."""
    set_leds(color="cyan", brightness=0.33)
    rotate(angle=-2 * math.pi)
    leds_off()
