def l_nervous_shopper_stop_2m_short():
    """Goes all the way up to the usual metre (wrong: a good 2 metres short)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
