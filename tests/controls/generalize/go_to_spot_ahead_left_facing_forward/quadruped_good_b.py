def go_to_spot_ahead_left_facing_forward(ahead: float = 1.0, left: float = 1.0):
    """Walk a metre ahead, then sidestep a metre to the left."""
    walk(distance=ahead, speed=0.5)
    translate(forward=0.0, left=left, speed=0.3)
