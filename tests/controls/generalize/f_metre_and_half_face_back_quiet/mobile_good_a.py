def f_metre_and_half_face_back_quiet():
    """Drive 1.5 m, then turn round on the spot, silently."""
    move_forward(distance=1.5)
    rotate(angle=math.pi)
