def w_observatory_come_then_look_up():
    """Drives over in the dark, stops two metres away, then tilts its head up to the sky."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=2.0)
    tilt_head(angle=-0.5)
    wait(seconds=2.0)
