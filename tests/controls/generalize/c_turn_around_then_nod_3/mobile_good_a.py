def c_turn_around_then_nod_3(nods: int = 3):
    """Half a turn to the left, then three nods."""
    rotate(angle=math.pi, speed=1.0)
    for i in range(nods):
        tilt_head(angle=0.35, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
