def y_ev_garage_back_to_mechanic():
    """Walks to her and sits facing her (wrong: its back is not to her)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    sit()
