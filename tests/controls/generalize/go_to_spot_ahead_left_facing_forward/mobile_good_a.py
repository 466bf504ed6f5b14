def go_to_spot_ahead_left_facing_forward(ahead: float = 1.0, left: float = 1.0, speed: float = 0.4):
    """Drive diagonally to the spot, then turn back to the original heading."""
    navigate_to(x=ahead, y=left, speed=speed)
    rotate(angle=-math.atan2(left, ahead), speed=1.0)
