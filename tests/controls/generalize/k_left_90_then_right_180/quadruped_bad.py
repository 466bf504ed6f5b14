def k_left_90_then_right_180():
    """Left 90, then only right 90 (wrong: right 180)."""
    rotate(angle=math.pi / 2)
    rotate(angle=-math.pi / 2)
