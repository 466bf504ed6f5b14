def l_nervous_shopper_stop_2m_short():
    """Faces the shopper and walks just over a metre towards them, leaving about 2 m."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    walk(distance=p.distance - 2.2, speed=0.3)
