def k_left_90_then_right_180():
    """Mirrors it: right 90, then left 180 (wrong directions)."""
    rotate(angle=-math.pi / 2)
    rotate(angle=math.pi)
