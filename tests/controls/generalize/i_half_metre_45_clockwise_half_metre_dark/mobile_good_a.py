def i_half_metre_45_clockwise_half_metre_dark():
    """Half a metre, 45 degrees right, half a metre, with the head and light untouched."""
    move_forward(distance=0.5)
    rotate(angle=-math.pi / 4)
    move_forward(distance=0.5)
