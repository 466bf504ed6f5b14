def c_head_still_turn_right_90():
    """Rotate a quarter turn right, body pose untouched."""
    rotate(angle=-math.pi / 2, speed=0.8)
