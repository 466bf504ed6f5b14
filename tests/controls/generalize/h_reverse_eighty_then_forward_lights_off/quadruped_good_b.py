def h_reverse_eighty_then_forward_lights_off():
    """Step straight back 0.8 m without turning, then walk forward 1.2 m at a brisker pace."""
    leds_off()
    translate(forward=-0.8, speed=0.3)
    walk(distance=1.2, speed=0.8)
