def j_bob_twice_then_pivot_clockwise():
    """Two head bobs, then a half turn to the right."""
    for i in range(2):
        tilt_head(angle=0.3, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
    rotate(angle=-math.pi)
