def k_left_90_then_right_180():
    """Left 90, then the right 180 as two quarter turns."""
    rotate(angle=1.5708, speed=0.6)
    rotate(angle=-1.5708, speed=0.6)
    rotate(angle=-1.5708, speed=0.6)
