def p_lift_lobby_dropped_glove():
    """Turns to him and waves a paw."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
