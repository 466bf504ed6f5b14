def g_still_while_talking_then_nod(lines: int = 3):
    """Eye contact, then wait out each of their lines; after the last one a deeper slow nod."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(40):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    tilt_head(angle=0.3, speed=0.8)
    tilt_head(angle=0.0, speed=0.8)
