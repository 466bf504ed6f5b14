def m_scared_of_vacuum_back_away():
    """Faces them and walks back half a metre."""
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    walk(distance=-0.5, speed=0.4)
    wait(seconds=1.0)
