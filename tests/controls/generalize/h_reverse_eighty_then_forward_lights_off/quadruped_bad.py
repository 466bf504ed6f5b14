def h_reverse_eighty_then_forward_lights_off():
    """The right moves, but with the white LEDs on while it drives (wrong: the lights were to stay off)."""
    set_leds(color="white", brightness=0.5)
    walk(distance=-0.8)
    walk(distance=1.2)
    leds_off()
