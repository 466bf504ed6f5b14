def g_metre_right_face_start():
    """Drive straight to (1, -1), then turn round to face the start point."""
    navigate_to(x=1.0, y=-1.0)
    rotate(angle=math.pi)
