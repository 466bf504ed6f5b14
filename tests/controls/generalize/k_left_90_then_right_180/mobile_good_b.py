def k_left_90_then_right_180():
    """Turns to world headings: +90, then -90."""
    face_heading(heading=math.radians(90), speed=0.8)
    wait(seconds=0.3)
    face_heading(heading=math.radians(-90), speed=0.8)
