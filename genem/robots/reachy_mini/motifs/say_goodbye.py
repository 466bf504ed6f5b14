def say_goodbye(text: str = "Goodbye! See you soon."):
    """Say goodbye: a friendly farewell to the person (waves an antenna, nods, says goodbye watching them go).

    text: text
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, duration=0.5)
    for i in range(2):
        set_antennas(left=1.0, right=0.0, duration=0.2)
        set_antennas(left=0.3, right=0.0, duration=0.2)
    set_antennas(duration=0.3)
    tilt_head(angle=0.3, duration=0.3)
    tilt_head(angle=0.0, duration=0.3)
    say(text=text, wait=False)
    for i in range(8):  # keep them in view while speaking
        person = nearest_person()
        if person is not None:
            look_at_person(person=person, duration=0.25)
