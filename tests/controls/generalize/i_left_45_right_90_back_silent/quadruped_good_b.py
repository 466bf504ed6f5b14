def i_left_45_right_90_back_silent():
    """Turn 45 degrees left; the 90 to the right as two 45-degree steps; then 45 back left, all slowly."""
    rotate(angle=math.pi / 4, speed=0.6)
    rotate(angle=-math.pi / 4, speed=0.6)
    rotate(angle=-math.pi / 4, speed=0.6)
    rotate(angle=math.pi / 4, speed=0.6)
