def d_half_turn_anticlockwise_then_metre(distance: float = 1.0):
    """One metre forward, then the half turn (wrong: the order is reversed)."""
    move_forward(distance=distance, speed=0.4)
    rotate(angle=math.pi, speed=1.0)
