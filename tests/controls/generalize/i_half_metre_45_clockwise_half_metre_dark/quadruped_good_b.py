def i_half_metre_45_clockwise_half_metre_dark():
    """Translate forward, turn right 45 degrees slowly, translate forward."""
    translate(forward=0.5)
    rotate(angle=-math.radians(45), speed=0.5)
    translate(forward=0.5)
