def x_two_hundred_anticlockwise_twenty_back():
    """200 deg left, then 20 deg right."""
    rotate(angle=math.radians(200))
    rotate(angle=-math.radians(20))
