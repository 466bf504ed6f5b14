def k_come_here_only_halfway():
    """Barely sets off: a quarter of the way (wrong: about halfway)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    walk(distance=p.distance * 0.2, speed=0.4)
    wait(seconds=1.0)
