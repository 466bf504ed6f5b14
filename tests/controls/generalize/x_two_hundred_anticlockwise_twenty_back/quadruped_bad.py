def x_two_hundred_anticlockwise_twenty_back():
    """Just a half turn left, no overshoot and back."""
    rotate(angle=math.pi)
