def o_classroom_test_whispered_come_here():
    """Turns to the pupil first, then creeps over slowly and stops a little over a metre away."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.6)
    look_at_person(person=p)
    navigate_to_person(person=p, distance=1.1, speed=0.3)
