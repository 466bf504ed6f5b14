def e_come_here_gently():
    """Rush over at full speed (wrong: no rushing)."""
    heard = listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.8, timeout=20.0)
