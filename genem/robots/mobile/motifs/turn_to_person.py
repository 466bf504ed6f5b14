def turn_to_person(speed: float = 1.0):
    """Turn to the person: turn the whole body to face the nearest person and look at them (stays put if nobody).

    speed: 0.2..1.5 rad/s
    """
    person = nearest_person()
    if person is None:
        return
    face_person(person=person, speed=speed)
    look_at_person(person=person, speed=2.0)
