def d_half_turn_anticlockwise_then_metre(distance: float = 1.0):
    """A half turn and a metre (wrong: clockwise)."""
    rotate(angle=-math.pi, speed=1.0)
    walk(distance=distance, speed=0.4)
