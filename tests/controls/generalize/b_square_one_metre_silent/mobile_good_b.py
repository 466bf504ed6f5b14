def b_square_one_metre_silent(side: float = 1.0):
    """Visit the square's corners counter-clockwise with navigate_to, then turn to face +x again."""
    navigate_to(x=side, y=0.0, speed=0.4)
    navigate_to(x=side, y=side, speed=0.4)
    navigate_to(x=0.0, y=side, speed=0.4)
    navigate_to(x=0.0, y=0.0, speed=0.4)
    rotate(angle=math.pi / 2, speed=0.8)
