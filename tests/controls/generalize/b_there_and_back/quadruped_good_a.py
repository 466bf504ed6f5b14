def b_there_and_back(distance: float = 2.0, speed: float = 0.5):
    """Walk 2 m forward, turn around, walk 2 m back."""
    walk(distance=distance, speed=speed)
    rotate(angle=math.pi, speed=1.0)
    walk(distance=distance, speed=speed)
