def t_zigzag_forward():
    """Mirrors the zigzag: right first, then left."""
    rotate(angle=-math.pi / 4)
    move_forward(distance=0.5)
    rotate(angle=math.pi / 2)
    move_forward(distance=0.5)
    rotate(angle=-math.pi / 4)
