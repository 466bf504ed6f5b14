def d_two_metres_left_another_half():
    """Drive to (2, 0), turn left to face +y, then drive to (2, 0.5)."""
    navigate_to(x=2.0, y=0.0, speed=0.6)
    rotate(angle=math.radians(90), speed=0.8)
    navigate_to(x=2.0, y=0.5, speed=0.3)
