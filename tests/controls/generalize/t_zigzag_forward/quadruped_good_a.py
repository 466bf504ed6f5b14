def t_zigzag_forward():
    """Relative turns and walks."""
    rotate(angle=math.pi / 4)
    walk(distance=0.5)
    rotate(angle=-math.pi / 2)
    walk(distance=0.5)
    rotate(angle=math.pi / 4)
