def go_to_spot_ahead_left_facing_forward(ahead: float = 1.0, left: float = 1.0, speed: float = 0.4):
    """Step diagonally to the spot without turning."""
    translate(forward=ahead, left=left, speed=speed)
