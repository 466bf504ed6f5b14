def i_half_metre_45_clockwise_half_metre_dark():
    """Walk half a metre, 45 degrees right, walk half a metre."""
    walk(distance=0.5)
    rotate(angle=-math.pi / 4)
    walk(distance=0.5)
