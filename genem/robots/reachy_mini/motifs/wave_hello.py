def wave_hello(times: int = 3):
    """Wave hello without words: a cheerful, silent greeting (looks at the person, waves one antenna, bobs the head).

    times: 1..6
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, duration=0.5)
    for i in range(times):
        set_antennas(left=0.0, right=1.0, duration=0.2)
        set_antennas(left=0.0, right=0.3, duration=0.2)
    set_antennas(duration=0.3)
    tilt_head(angle=0.25, duration=0.25)
    if person is not None:
        look_at_person(person=person, duration=0.25)
    else:
        tilt_head(angle=0.0, duration=0.25)
