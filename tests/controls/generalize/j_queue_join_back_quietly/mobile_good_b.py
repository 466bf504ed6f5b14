def j_queue_join_back_quietly():
    """Follows up to a metre from them with the person-tracking drive, eyes on them."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    navigate_to_person(person=p, distance=1.0, speed=0.3, timeout=10.0)
    wait(seconds=2.0)
