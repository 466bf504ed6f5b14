def creep_forward_one_metre_slowly(distance: float = 1.0, speed: float = 0.4):
    """Walk one metre ahead, 'slowly' at 0.4 m/s."""
    walk(distance=distance, speed=speed)
