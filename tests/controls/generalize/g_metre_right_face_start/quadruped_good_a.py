def g_metre_right_face_start():
    """Step diagonally forward and to the right without turning, then turn to face the start point."""
    translate(forward=1.0, left=-1.0)
    rotate(angle=3 * math.pi / 4)
