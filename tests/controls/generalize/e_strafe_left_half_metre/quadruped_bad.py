def e_strafe_left_half_metre():
    """Turn left, walk half a metre, turn back (wrong: the body turns)."""
    rotate(angle=math.pi / 2, speed=1.0)
    walk(distance=0.5, speed=0.4)
    rotate(angle=-math.pi / 2, speed=1.0)
