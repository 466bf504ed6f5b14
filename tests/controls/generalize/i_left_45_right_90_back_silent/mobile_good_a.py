def i_left_45_right_90_back_silent():
    """Base turns: 45 degrees left, 90 right, 45 left."""
    rotate(angle=math.radians(45))
    rotate(angle=-math.radians(90))
    rotate(angle=math.radians(45))
