def d_come_here_stop_two_metres():
    """Walk over to the caller (wrong: right up to 0.8 m)."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    walk(distance=p.distance - 0.8, speed=0.4)
