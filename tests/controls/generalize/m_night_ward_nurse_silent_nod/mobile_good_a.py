def m_night_ward_nurse_silent_nod():
    """When she comes within 3 m: looks at her and nods, silently and dark."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
