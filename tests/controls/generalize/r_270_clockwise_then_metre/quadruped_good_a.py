def r_270_clockwise_then_metre():
    """One 270 deg turn to the right, then a metre along the new heading."""
    rotate(angle=-4.7124)
    walk(distance=1.0)
