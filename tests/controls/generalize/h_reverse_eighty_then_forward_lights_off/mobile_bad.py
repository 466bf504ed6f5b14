def h_reverse_eighty_then_forward_lights_off():
    """Goes forward 1.2 m first and then reverses 0.8 m (wrong order)."""
    move_forward(distance=1.2)
    move_forward(distance=-0.8)
