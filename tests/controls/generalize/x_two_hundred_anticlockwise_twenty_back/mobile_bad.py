def x_two_hundred_anticlockwise_twenty_back():
    """Clockwise first: 200 deg right, then 20 deg left."""
    rotate(angle=-math.radians(200))
    rotate(angle=math.radians(20))
