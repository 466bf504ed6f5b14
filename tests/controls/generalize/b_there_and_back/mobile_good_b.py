def b_there_and_back(out_x: float = 2.0):
    """Navigate to the point two metres ahead, then navigate back to the start (turning round on the way)."""
    navigate_to(x=out_x, y=0.0, speed=0.4)
    navigate_to(x=0.0, y=0.0, speed=0.4)
