def e_look_left_three_seconds_back():
    """Turn the base left, hold, turn back."""
    rotate(angle=math.radians(50), speed=1.0)
    wait(seconds=2.8)
    rotate(angle=-math.radians(50), speed=1.0)
