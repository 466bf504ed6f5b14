def g_metre_right_face_start():
    """Goes a metre forward and a metre to the left (wrong side), then faces the start."""
    navigate_to(x=1.0, y=1.0)
    rotate(angle=math.pi)
