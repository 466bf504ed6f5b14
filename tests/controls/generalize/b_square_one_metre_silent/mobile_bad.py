def b_square_one_metre_silent(side: float = 1.0):
    """A one-metre square turning right at each corner (wrong direction)."""
    for i in range(4):
        move_forward(distance=side, speed=0.5)
        rotate(angle=-math.pi / 2, speed=1.0)
