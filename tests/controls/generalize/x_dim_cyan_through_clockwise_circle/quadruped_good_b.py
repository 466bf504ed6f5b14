def x_dim_cyan_through_clockwise_circle():
    """Cyan at 0.35 through four quarter turns right."""
    set_leds(color="cyan", brightness=0.35)
    for i in range(4):
        rotate(angle=-math.pi / 2, speed=0.9)
    leds_off()
