def w_observatory_come_then_look_up():
    """Walks over and pitches its nose down at the ground (wrong: it never looks up)."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=2.0)
    set_body_pose(pitch=0.3)
    wait(seconds=2.0)
