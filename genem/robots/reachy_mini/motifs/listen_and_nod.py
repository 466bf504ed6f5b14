def listen_and_nod(seconds: float = 6.0):
    """Listen attentively: keep eye contact with the speaker, antennas forward, with small nods now and then.

    seconds: 2.0..30.0 s
    """
    nods = max(1, int(seconds / 2.0))
    set_antennas(left=-0.3, right=-0.3, duration=0.3)
    for i in range(nods):
        person = nearest_person()
        if person is not None:
            look_at_person(person=person, duration=0.4)
        wait(seconds=seconds / nods - 1.0)
        tilt_head(angle=0.2, duration=0.3)
        if person is not None:
            look_at_person(person=person, duration=0.3)
        else:
            tilt_head(angle=0.0, duration=0.3)
