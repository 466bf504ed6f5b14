def i_left_45_right_90_back_silent():
    """Turns right first, then left, then back (wrong direction order)."""
    rotate(angle=-math.radians(45))
    rotate(angle=math.radians(90))
    rotate(angle=-math.radians(45))
