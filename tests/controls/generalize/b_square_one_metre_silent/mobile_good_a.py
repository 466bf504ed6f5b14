def b_square_one_metre_silent(side: float = 1.0, corners: int = 4):
    """Drive one metre and turn left a quarter turn, four times."""
    for i in range(corners):
        move_forward(distance=side, speed=0.5)
        rotate(angle=math.pi / 2, speed=1.0)
