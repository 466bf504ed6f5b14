def k_left_90_then_right_180():
    """A quarter turn left, then a half turn right."""
    rotate(angle=math.pi / 2)
    rotate(angle=-math.pi)
