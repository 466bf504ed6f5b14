def offer_paw(seconds: float = 2.0, leg: str = "right"):
    """Offer paw: hold a front paw up towards the person, like offering a handshake.

    seconds: 0.5..10.0 s
    leg: side
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    raise_front_leg(leg=leg, height=0.2)
    wait(seconds=seconds)
    lower_front_leg(leg=leg)
