def j_bob_twice_then_pivot_clockwise():
    """Two bigger, slower bobs, a pause, then the pivot right in two quarter turns."""
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=-0.1, speed=1.0)
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    wait(seconds=0.5)
    rotate(angle=-math.pi / 2, speed=0.8)
    rotate(angle=-math.pi / 2, speed=0.8)
