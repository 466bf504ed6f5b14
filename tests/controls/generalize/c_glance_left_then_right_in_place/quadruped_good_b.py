def c_glance_left_then_right_in_place(angle: float = 0.5):
    """Rotate on the spot to the left, then to the right, and back to the front."""
    rotate(angle=angle, speed=0.8)
    rotate(angle=-2 * angle, speed=0.8)
    rotate(angle=angle, speed=0.8)
