def watch_person(seconds: float = 3.0):
    """Watch the person: keep eye contact with the nearest person for a while, following them with head and body.

    seconds: 0.5..30.0 s
    """
    for i in range(max(1, int(round(seconds / 0.5)))):
        person = nearest_person()
        if person is not None:
            look_at_person(person=person, duration=0.3)
        wait(seconds=0.5)
