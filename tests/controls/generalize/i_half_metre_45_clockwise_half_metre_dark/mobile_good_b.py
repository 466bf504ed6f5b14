def i_half_metre_45_clockwise_half_metre_dark():
    """The same path driven to world points, slowly."""
    navigate_to(x=0.5, y=0.0, speed=0.3)
    rotate(angle=-math.radians(45), speed=0.6)
    move_forward(distance=0.5, speed=0.3)
