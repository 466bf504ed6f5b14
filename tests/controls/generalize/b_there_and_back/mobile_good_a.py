def b_there_and_back(distance: float = 2.0, speed: float = 0.5):
    """Drive 2 m forward, turn around, drive 2 m back."""
    move_forward(distance=distance, speed=speed)
    rotate(angle=math.pi, speed=1.0)
    move_forward(distance=distance, speed=speed)
