def creep_forward_one_metre_slowly(distance: float = 1.0, speed: float = 0.15):
    """Drive one metre ahead at a crawl."""
    move_forward(distance=distance, speed=speed)
