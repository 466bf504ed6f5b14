def e_nod_only_when_asked():
    """Watch them until the question has been asked and they are quiet, then two yes-nods."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    for i in range(300):
        p = nearest_person()
        if p is None:
            return
        if "get that" in p.last_said and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    for i in range(2):
        set_body_pose(pitch=0.3, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
