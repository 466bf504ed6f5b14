def go_to_spot_ahead_left_facing_forward(side: float = 1.0, speed: float = 0.5):
    """Along two sides of a square: left a metre, then ahead a metre, squaring up at the end."""
    rotate(angle=math.pi / 2, speed=1.0)
    move_forward(distance=side, speed=speed)
    rotate(angle=-math.pi / 2, speed=1.0)
    move_forward(distance=side, speed=speed)
