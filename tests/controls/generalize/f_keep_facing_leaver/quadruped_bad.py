def f_keep_facing_leaver():
    """Follows them (wrong: it was not to follow)."""
    wait(seconds=1.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, speed=0.5, timeout=15.0)
