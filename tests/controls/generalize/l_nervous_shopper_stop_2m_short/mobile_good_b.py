def l_nervous_shopper_stop_2m_short(gap: float = 2.1):
    """Drives slowly to a point about 2.1 m short of the shopper, then turns to face them."""
    p = nearest_person()
    if p is None:
        return
    k = max(0.0, (p.distance - gap) / p.distance)
    navigate_to(x=p.x * k, y=p.y * k, speed=0.3)
    face_person(person=p)
