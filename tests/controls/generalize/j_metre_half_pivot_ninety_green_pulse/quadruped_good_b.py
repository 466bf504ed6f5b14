def j_metre_half_pivot_ninety_green_pulse():
    """Navigate to 1.5 m ahead, then pulse green over a slow pivot left."""
    navigate_to(x=1.5, y=0.0, speed=0.6)
    set_leds(color="green", pattern="pulse", brightness=0.8)
    rotate(angle=1.57, speed=0.6)
    leds_off()
