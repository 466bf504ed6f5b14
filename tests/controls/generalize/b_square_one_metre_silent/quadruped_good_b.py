def b_square_one_metre_silent(side: float = 1.0):
    """Walk the first side, then for each further side turn left and walk, and a last left turn to face +x."""
    walk(distance=side, speed=0.4)
    for i in range(3):
        rotate(angle=math.pi / 2, speed=0.8)
        walk(distance=side, speed=0.4)
    rotate(angle=math.pi / 2, speed=0.8)
