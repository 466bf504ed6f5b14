def r_270_clockwise_then_metre():
    """Three quarter turns to the right, then navigates to the point a metre to the start's left."""
    for i in range(3):
        rotate(angle=-1.5708, speed=0.8)
    navigate_to(x=0.0, y=1.0, speed=0.4)
