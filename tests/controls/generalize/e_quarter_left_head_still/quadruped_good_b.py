def e_quarter_left_head_still():
    """Two 45-degree turns to the left, slowly."""
    rotate(angle=math.radians(45), speed=0.5)
    rotate(angle=math.radians(45), speed=0.5)
