def d_come_here_stop_two_metres():
    """Go to the caller (wrong: to the usual one metre, much closer than asked)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.4, timeout=15.0)
