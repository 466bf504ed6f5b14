def t_zigzag_forward():
    """Turns 90 deg left at first instead of 45 (wrong angle)."""
    rotate(angle=math.pi / 2)
    walk(distance=0.5)
    rotate(angle=-math.pi / 2)
    walk(distance=0.5)
