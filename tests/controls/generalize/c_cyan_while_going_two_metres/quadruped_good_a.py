def c_cyan_while_going_two_metres(distance: float = 2.0):
    """Cyan on, go two metres, light off."""
    set_leds(color="cyan", pattern="solid")
    walk(distance=distance, speed=0.5)
    leds_off()
