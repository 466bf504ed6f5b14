def h_quarter_right_pause_twice_more():
    """Three quarter turns, but to the left (wrong direction)."""
    rotate(angle=math.pi / 2)
    wait(seconds=2.0)
    rotate(angle=math.pi / 2)
    rotate(angle=math.pi / 2)
