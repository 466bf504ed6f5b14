def j_bob_twice_then_pivot_clockwise():
    """Two bobs, then pivots anticlockwise (wrong direction)."""
    for i in range(2):
        tilt_head(angle=0.3, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
    rotate(angle=math.pi)
