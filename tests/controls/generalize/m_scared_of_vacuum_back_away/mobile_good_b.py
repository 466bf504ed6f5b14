def m_scared_of_vacuum_back_away():
    """Hears the call, faces them, backs straight away from them 0.45 m with the head dipped warily."""
    listen(timeout=3.0)
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    move_forward(distance=-0.45, speed=0.5)
    tilt_head(angle=0.1)
    wait(seconds=1.5)
