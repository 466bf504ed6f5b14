def e_quarter_left_head_still():
    """A quarter turn of the base to the left; the head stays as it is."""
    rotate(angle=math.pi / 2, speed=0.8)
