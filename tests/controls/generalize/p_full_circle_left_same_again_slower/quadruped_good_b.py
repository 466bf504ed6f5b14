def p_full_circle_left_same_again_slower():
    """Four quarter turns at 1 rad/s, then four at 0.6 rad/s."""
    for i in range(4):
        rotate(angle=math.pi / 2, speed=1.0)
    for i in range(4):
        rotate(angle=math.pi / 2, speed=0.6)
