def c_head_still_turn_right_90():
    """Rotate the base a quarter turn right; the head is not touched."""
    rotate(angle=-math.pi / 2, speed=1.0)
