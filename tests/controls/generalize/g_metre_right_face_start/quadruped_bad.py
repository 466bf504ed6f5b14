def g_metre_right_face_start():
    """Gets to the spot, then just turns to face the opposite way (wrong: that faces past the start point)."""
    translate(forward=1.0, left=-1.0)
    rotate(angle=math.pi)
