def e_triangle_back_to_start(side: float = 1.0):
    """Right-angle turns (wrong: that is not a triangle and it does not close)."""
    for i in range(3):
        move_forward(distance=side, speed=0.5)
        rotate(angle=math.radians(90), speed=1.0)
