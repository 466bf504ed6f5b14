def f_charging_heard_you():
    """Walks over to them (wrong: it cannot leave its spot)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
    wave_front_leg(leg="right", times=1)
