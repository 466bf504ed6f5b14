def l_canteen_queue_wait_your_turn():
    """Looks at the person ahead and simply waits, quiet and dark."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait(seconds=8.0)
