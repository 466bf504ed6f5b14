def n_full_turn_clockwise_then_opposite():
    """Two half turns clockwise, then two half turns anticlockwise, at a gentle speed."""
    for i in range(2):
        rotate(angle=-math.pi, speed=0.8)
    for i in range(2):
        rotate(angle=math.pi, speed=0.8)
