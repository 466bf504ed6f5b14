def w_observatory_come_then_look_up():
    """Walks over, stops two metres away, then points its nose up at the sky."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=2.0)
    set_body_pose(pitch=-0.35)
    wait(seconds=2.0)
