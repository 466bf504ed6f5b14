def l_nervous_shopper_stop_2m_short():
    """Heads over and stops two metres from the shopper."""
    listen(timeout=3.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=2.0, speed=0.4)
