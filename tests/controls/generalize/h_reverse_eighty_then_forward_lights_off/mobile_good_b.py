def h_reverse_eighty_then_forward_lights_off():
    """Make sure the light is off, reverse in two slow 40 cm steps, then roll forward 1.2 m in two steps."""
    lights_off()
    move_forward(distance=-0.4, speed=0.3)
    move_forward(distance=-0.4, speed=0.3)
    move_forward(distance=0.6, speed=0.6)
    move_forward(distance=0.6, speed=0.6)
