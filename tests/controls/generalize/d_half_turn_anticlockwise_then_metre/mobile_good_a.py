def d_half_turn_anticlockwise_then_metre(distance: float = 1.0):
    """Half a turn to the left, then one metre straight ahead."""
    rotate(angle=math.pi, speed=1.0)
    move_forward(distance=distance, speed=0.4)
