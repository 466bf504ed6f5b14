def d_half_turn_anticlockwise_then_metre(distance: float = 1.0):
    """Half a turn to the left, then walk one metre."""
    rotate(angle=math.pi, speed=1.0)
    walk(distance=distance, speed=0.4)
