def h_yellow_while_turning_round():
    """A dimmer yellow through a slow half turn to the right, then off."""
    set_light(color="yellow", brightness=0.7)
    rotate(angle=-math.pi, speed=0.8)
    lights_off()
