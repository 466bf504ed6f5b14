def i_left_45_right_90_back_silent():
    """Base turns: 45 degrees left, 90 right, 45 left."""
    rotate(angle=math.pi / 4)
    rotate(angle=-math.pi / 2)
    rotate(angle=math.pi / 4)
