def f_metre_and_half_face_back_quiet():
    """Walk 1.5 m, then turn round on the spot, silently."""
    walk(distance=1.5)
    rotate(angle=math.pi)
