def m_night_ward_nurse_silent_nod():
    """Turns to face her as she comes by and gives a slow nod."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p)
    set_body_pose(pitch=0.25, speed_scale=0.4)
    set_body_pose(pitch=0.0, speed_scale=0.4)
    wait(seconds=0.5)
