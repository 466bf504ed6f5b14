def h_yellow_while_turning_round():
    """Yellow on, a half turn left, light off."""
    set_light(color="yellow")
    rotate(angle=math.pi)
    lights_off()
