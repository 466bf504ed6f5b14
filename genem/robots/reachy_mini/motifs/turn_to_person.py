def turn_to_person(seconds: float = 1.0):
    """Turn to the person: turn the body to face the nearest person and look at them (stays put if nobody).

    seconds: 0.3..4.0 s
    """
    person = nearest_person()
    if person is None:
        return
    turn_body(angle=max(-2.79, min(2.79, person.bearing)), duration=seconds)
    look_at_person(person=person, duration=0.5)
