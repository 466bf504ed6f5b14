def b_there_and_back(distance: float = 2.0):
    """Walk out, turn around, walk back (wrong: only one metre out and back)."""
    walk(distance=distance / 2, speed=0.5)
    rotate(angle=math.pi, speed=1.0)
    walk(distance=distance / 2, speed=0.5)
