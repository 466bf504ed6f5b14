def f_metre_and_half_face_back_quiet():
    """Go to the point 1.5 m ahead, then turn round clockwise, slowly."""
    navigate_to(x=1.5, y=0.0, speed=0.4)
    rotate(angle=-math.pi, speed=0.8)
