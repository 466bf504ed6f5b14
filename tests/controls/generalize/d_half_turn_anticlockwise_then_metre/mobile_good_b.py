def d_half_turn_anticlockwise_then_metre():
    """Two left quarter turns, then drive to the point one metre behind the start."""
    rotate(angle=math.pi / 2, speed=0.8)
    rotate(angle=math.pi / 2, speed=0.8)
    navigate_to(x=-1.0, y=0.0, speed=0.5)
