def l_nervous_shopper_stop_2m_short():
    """Only turns to face them and stays where it is (wrong: come closer)."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    wait(seconds=2.0)
