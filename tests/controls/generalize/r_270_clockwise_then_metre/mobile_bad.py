def r_270_clockwise_then_metre():
    """Turns 270 deg anticlockwise (wrong way round: to the left), then drives a metre."""
    rotate(angle=4.7124)
    move_forward(distance=1.0)
