def e_look_left_three_seconds_back():
    """Turn the whole base left, hold, turn back."""
    rotate(angle=math.radians(60), speed=1.2)
    wait(seconds=2.6)
    rotate(angle=-math.radians(60), speed=1.2)
