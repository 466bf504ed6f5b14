def i_left_45_right_90_back_silent():
    """Left 45 and right 90, but never the final turn back (wrong: it ends facing 45 degrees right)."""
    rotate(angle=math.pi / 4)
    rotate(angle=-math.pi / 2)
