def y_ev_garage_back_to_mechanic():
    """Goes to her, stopping a metre away, then turns its back to her."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    rotate(angle=3.1416)
