def j_queue_join_back_quietly():
    """Person-tracking walk to 1.2 m from them, then a patient wait."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, speed=0.4, timeout=10.0)
    wait(seconds=3.0)
