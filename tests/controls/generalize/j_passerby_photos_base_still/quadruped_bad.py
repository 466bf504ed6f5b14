def j_passerby_photos_base_still():
    """Turns to face them before waving (wrong: the base was not to move)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
