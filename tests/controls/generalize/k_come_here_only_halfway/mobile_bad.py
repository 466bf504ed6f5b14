def k_come_here_only_halfway():
    """Goes all the way up to them (wrong: only about halfway)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.9)
