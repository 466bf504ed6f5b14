def wave_hello(times: int = 2, leg: str = "right"):
    """Wave hello: wave a front paw at the nearest person, to greet or say goodbye.

    times: 1..10
    leg: side
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    wave_front_leg(leg=leg, times=times)
