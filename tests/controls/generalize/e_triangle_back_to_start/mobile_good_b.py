def e_triangle_back_to_start():
    """The three corners as points, stopping back at the start (no last turn)."""
    navigate_to(x=1.0, y=0.0, speed=0.4)
    navigate_to(x=0.5, y=0.866, speed=0.4)
    navigate_to(x=0.0, y=0.0, speed=0.4)
