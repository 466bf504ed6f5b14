def w_observatory_come_then_look_up():
    """Switches on a white light to see its way (wrong: no light in the dark)."""
    p = nearest_person()
    if p is None:
        return
    set_light(color="white", brightness=0.5)
    navigate_to_person(person=p, distance=2.0)
    tilt_head(angle=-0.5)
    wait(seconds=2.0)
