def f_busy_nod_stay():
    """Nods as soon as it sees them coming (wrong: before they have stopped)."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    set_body_pose(pitch=0.3, speed_scale=0.9)
    set_body_pose(pitch=0.0, speed_scale=0.9)
    wait(seconds=4.0)
