def k_come_here_only_halfway():
    """Faces them, nods, drives half their distance, and waits looking at them."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    tilt_head(angle=0.25)
    tilt_head(angle=0.0)
    move_forward(distance=p.distance * 0.45, speed=0.3)
    look_at_person(person=p)
    wait(seconds=2.0)
