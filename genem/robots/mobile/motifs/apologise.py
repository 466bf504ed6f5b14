def apologise(text: str = "Sorry, my mistake."):
    """Apologise: say sorry for a mistake, looking at the person with a sad sound and a lowered head.

    text: text
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, speed=2.0)
    play_sound(sound="sad")
    tilt_head(angle=0.4, speed=1.0)
    say(text=text)
    if person is not None:
        look_at_person(person=person, speed=1.0)
    else:
        tilt_head(angle=0.0, speed=1.0)
