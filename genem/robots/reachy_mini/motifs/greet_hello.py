def greet_hello(text: str = "Hello! Nice to see you."):
    """Greet: a friendly spoken hello, turned to the person with a nod and a happy antenna wiggle.

    text: text
    """
    person = nearest_person()
    for i in range(20):  # someone still walking up: let them arrive (up to 6 s)
        if person is None or not person.walking or person.distance < 2.0:
            break
        wait(seconds=0.3)
        person = nearest_person()
    if person is not None:
        look_at_person(person=person, duration=0.6)
    tilt_head(angle=0.3, duration=0.25)
    if person is None:
        tilt_head(angle=0.0, duration=0.25)
    else:
        look_at_person(person=person, duration=0.25)
    wiggle_antennas(times=2, amplitude=0.4, mirrored=True)
    say(text=text)
