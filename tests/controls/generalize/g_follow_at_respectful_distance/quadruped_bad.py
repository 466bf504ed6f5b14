def g_follow_at_respectful_distance():
    """Follows right on their heels (wrong: not a respectful distance)."""
    p = nearest_person()
    if p is None:
        return
    wait(seconds=1.2)
    navigate_to_person(person=p, distance=0.6, speed=0.8, timeout=30.0)
