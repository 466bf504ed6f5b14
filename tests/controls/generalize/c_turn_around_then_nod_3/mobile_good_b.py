def c_turn_around_then_nod_3():
    """Half a turn to the right, a pause, three quick nods."""
    rotate(angle=-math.pi, speed=0.8)
    wait(seconds=0.3)
    for i in range(3):
        tilt_head(angle=0.25, speed=2.5)
        tilt_head(angle=0.0, speed=2.5)
