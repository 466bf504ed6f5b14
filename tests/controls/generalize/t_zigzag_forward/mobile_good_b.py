def t_zigzag_forward():
    """Navigate to the two corners of the zigzag, then face the start heading."""
    navigate_to(x=0.354, y=0.354, speed=0.4)
    navigate_to(x=0.707, y=0.0, speed=0.4)
    face_heading(heading=0.0)
