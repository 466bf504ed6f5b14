def m_night_ward_nurse_silent_nod():
    """When she comes within 3 m: one body nod, silently and dark."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    set_body_pose(pitch=0.3)
    stand()
