def c_glance_left_then_right_in_place(angle: float = 0.6):
    """Turn the whole robot on the spot: left, then right, then back to the start heading."""
    rotate(angle=angle, speed=1.0)
    rotate(angle=-2 * angle, speed=1.0)
    rotate(angle=angle, speed=1.0)
