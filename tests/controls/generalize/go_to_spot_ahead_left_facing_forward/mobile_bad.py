def go_to_spot_ahead_left_facing_forward(ahead: float = 1.0, left: float = 1.0, speed: float = 0.4):
    """Drive diagonally to the spot (and stay facing the way it drove)."""
    navigate_to(x=ahead, y=left, speed=speed)
