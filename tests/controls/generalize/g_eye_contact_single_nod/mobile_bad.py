def g_eye_contact_single_nod():
    """Looks at them and nods twice once they stop (wrong: a single nod)."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            break
        wait(seconds=0.1)
    look_at_person(person=p)
    for i in range(2):
        tilt_head(angle=0.1, speed=1.5)
        look_at_person(person=p)
    wait(seconds=2.0)
