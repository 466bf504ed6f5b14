def k_come_here_only_halfway():
    """After the call: drive to the point halfway between it and them, and wait there."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to(x=p.x / 2, y=p.y / 2, speed=0.4)
    face_person(person=p)
    wait(seconds=1.0)
