def x_two_hundred_anticlockwise_twenty_back():
    """Two 100 deg steps left, then 20 deg back right."""
    rotate(angle=math.radians(100), speed=0.8)
    rotate(angle=math.radians(100), speed=0.8)
    wait(seconds=0.3)
    rotate(angle=-math.radians(20), speed=0.5)
