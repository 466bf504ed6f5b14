def h_yellow_while_turning_round():
    """Half-bright yellow during a slow clockwise half turn, then off."""
    set_leds(color="yellow", brightness=0.5)
    rotate(angle=-math.pi, speed=0.6)
    leds_off()
