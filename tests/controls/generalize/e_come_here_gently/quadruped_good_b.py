def e_come_here_gently(stop_at: float = 1.2):
    """Turn towards them, walk up at a stroll, and face them again at the end."""
    heard = listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.6)
    walk(distance=p.distance - stop_at, speed=0.3)
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=0.6)
