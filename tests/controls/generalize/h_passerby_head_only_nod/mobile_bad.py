def h_passerby_head_only_nod():
    """Turns the whole base to follow them, and nods (wrong: the head only)."""
    nodded = False
    for i in range(110):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.5)
        if not nodded and p.distance < 2.8:
            tilt_head(angle=0.3, speed=3.0)
            tilt_head(angle=0.0, speed=3.0)
            nodded = True
        wait(seconds=0.1)
