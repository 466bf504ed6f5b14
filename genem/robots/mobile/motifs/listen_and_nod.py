def listen_and_nod(seconds: float = 6.0):
    """Listen attentively: keep eye contact with the speaker and give small nods now and then.

    seconds: 2.0..30.0 s
    """
    nods = max(1, int(seconds / 2.0))
    for i in range(nods):
        person = nearest_person()
        if person is not None:
            look_at_person(person=person, speed=2.0)
        wait(seconds=seconds / nods - 0.4)
        tilt_head(angle=0.2, speed=2.0)
        if person is not None:
            look_at_person(person=person, speed=2.0)
        else:
            tilt_head(angle=0.0, speed=2.0)
