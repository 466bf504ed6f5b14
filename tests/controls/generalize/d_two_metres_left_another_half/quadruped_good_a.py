def d_two_metres_left_another_half():
    """Walk two metres, turn left a quarter, walk half a metre more."""
    walk(distance=2.0, speed=0.5)
    rotate(angle=math.pi / 2, speed=1.0)
    walk(distance=0.5, speed=0.5)
