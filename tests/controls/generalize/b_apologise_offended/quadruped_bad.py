def b_apologise_offended(distance: float = 1.0):
    """Silently follow the person (wrong: it never apologises, and keeps pressing after them)."""
    wait(seconds=1.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(p, distance=distance, speed=0.6, timeout=10.0)
