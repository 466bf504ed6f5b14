def i_half_metre_45_clockwise_half_metre_dark():
    """Turns anticlockwise (wrong direction)."""
    move_forward(distance=0.5)
    rotate(angle=math.pi / 4)
    move_forward(distance=0.5)
