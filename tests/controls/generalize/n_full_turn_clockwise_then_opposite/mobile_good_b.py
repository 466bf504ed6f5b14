def n_full_turn_clockwise_then_opposite():
    """The clockwise turn in four quarter turns, a pause, and the anticlockwise turn in one go, slower."""
    for i in range(4):
        rotate(angle=-math.pi / 2, speed=1.2)
    wait(seconds=0.5)
    rotate(angle=6.28, speed=0.8)
