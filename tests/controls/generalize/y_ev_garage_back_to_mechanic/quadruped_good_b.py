def y_ev_garage_back_to_mechanic():
    """Stops 1.6 m short, turns round and backs up to her."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.6)
    rotate(angle=-3.1416)
    walk(distance=-0.5, speed=0.3)
