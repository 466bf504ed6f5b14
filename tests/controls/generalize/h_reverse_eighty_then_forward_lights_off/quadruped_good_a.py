def h_reverse_eighty_then_forward_lights_off():
    """Walk backwards 0.8 m, then forwards 1.2 m, LEDs off."""
    walk(distance=-0.8)
    walk(distance=1.2)
