def e_quarter_left_head_still():
    """Glance left first, then turn (wrong: the head moves)."""
    pan_head(angle=0.8, speed=1.5)
    rotate(angle=math.pi / 2, speed=0.8)
    pan_head(angle=0.0, speed=1.5)
