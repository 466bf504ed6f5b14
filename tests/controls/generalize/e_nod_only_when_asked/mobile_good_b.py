def e_nod_only_when_asked():
    """Watch them until the question has been asked and they are quiet, then two yes-nods."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(300):
        p = nearest_person()
        if p is None:
            return
        if "get that" in p.last_said and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    for i in range(2):
        tilt_head(angle=0.4, speed=1.2)
        tilt_head(angle=0.0, speed=1.2)
