def b_square_one_metre_silent(side: float = 1.0, corners: int = 4):
    """Walk one metre and turn left a quarter turn, four times."""
    for i in range(corners):
        walk(distance=side, speed=0.5)
        rotate(angle=1.5708, speed=1.0)
