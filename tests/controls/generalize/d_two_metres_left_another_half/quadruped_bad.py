def d_two_metres_left_another_half():
    """Two metres, then half a metre to the left (wrong: it strafes and never turns)."""
    walk(distance=2.0, speed=0.5)
    translate(forward=0.0, left=0.5, speed=0.3)
