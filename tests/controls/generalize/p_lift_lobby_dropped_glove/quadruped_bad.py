def p_lift_lobby_dropped_glove():
    """Only a body nod: he isn't looking, so it goes unnoticed."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
