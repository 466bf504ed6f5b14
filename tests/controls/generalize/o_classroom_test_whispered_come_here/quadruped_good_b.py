def o_classroom_test_whispered_come_here():
    """Turns to face the pupil, then walks straight to a metre short of them, slowly."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.6)
    p = nearest_person()
    walk(distance=p.distance - 1.0, speed=0.3)
