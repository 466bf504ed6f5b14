def f_metre_and_half_face_back_quiet():
    """Step 1.5 m forward, then turn round clockwise in two halves."""
    translate(forward=1.5, speed=0.5)
    rotate(angle=-math.pi / 2, speed=0.8)
    rotate(angle=-math.pi / 2, speed=0.8)
