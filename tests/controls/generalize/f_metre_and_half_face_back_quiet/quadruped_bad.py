def f_metre_and_half_face_back_quiet():
    """Turn round first, then walk 1.5 m (wrong: it ends behind where it started)."""
    rotate(angle=math.pi)
    walk(distance=1.5)
