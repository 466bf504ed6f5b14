def h_reverse_eighty_then_forward_lights_off():
    """Back 0.8 m, then forward 1.2 m, the light never on."""
    move_forward(distance=-0.8)
    move_forward(distance=1.2)
