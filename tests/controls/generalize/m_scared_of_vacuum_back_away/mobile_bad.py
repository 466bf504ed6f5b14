def m_scared_of_vacuum_back_away():
    """Goes over to them when called (wrong: it is scared, so back away)."""
    p = nearest_person()
    if p is not None:
        navigate_to_person(person=p, distance=1.0)
