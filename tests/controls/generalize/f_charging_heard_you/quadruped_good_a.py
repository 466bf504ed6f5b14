def f_charging_heard_you():
    """When they call, face them and wave a paw."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    wave_front_leg(leg="left", times=1)
