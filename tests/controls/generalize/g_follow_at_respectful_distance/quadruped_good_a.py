def g_follow_at_respectful_distance():
    """Track them at a metre and a half until they stop."""
    p = nearest_person()
    if p is None:
        return
    wait(seconds=1.2)
    navigate_to_person(person=p, distance=1.5, speed=0.5, timeout=30.0)
