def b_there_and_back(half: float = 1.0):
    """Walk out in two one-metre legs, turn round to the right, and walk back to the start point."""
    walk(distance=half, speed=0.6)
    walk(distance=half, speed=0.6)
    rotate(angle=-math.pi, speed=0.8)
    navigate_to(x=0.0, y=0.0, speed=0.6)
