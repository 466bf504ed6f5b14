def g_eye_contact_single_nod():
    """Watch them all the way in; when they stop, a slow nod, then hold their gaze a while."""
    for i in range(100):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        if p.distance < 2.0 and not p.walking:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.25, speed=0.8)
    look_at_person(person=p, speed=0.8)
    for i in range(20):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
