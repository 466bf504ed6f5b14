def e_look_left_three_seconds_back():
    """Look left and stay there (wrong: it never looks ahead again)."""
    rotate(angle=math.radians(50), speed=1.0)
    wait(seconds=3.0)
