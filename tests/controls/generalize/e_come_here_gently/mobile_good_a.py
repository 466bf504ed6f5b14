def e_come_here_gently():
    """When they call, go to them slowly and stop a metre away, facing them."""
    heard = listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.35, timeout=20.0)
