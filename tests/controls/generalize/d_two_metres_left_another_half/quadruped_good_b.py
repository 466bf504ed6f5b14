def d_two_metres_left_another_half():
    """Walk the two metres in two halves, turn left 90 degrees, and step 50 cm forward."""
    walk(distance=1.0, speed=0.6)
    walk(distance=1.0, speed=0.6)
    rotate(angle=math.radians(90), speed=0.7)
    translate(forward=0.5, left=0.0, speed=0.3)
