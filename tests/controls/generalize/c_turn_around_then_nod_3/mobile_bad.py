def c_turn_around_then_nod_3():
    """Turn around and nod (wrong: only twice)."""
    rotate(angle=math.pi, speed=1.0)
    for i in range(2):
        tilt_head(angle=0.35, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
