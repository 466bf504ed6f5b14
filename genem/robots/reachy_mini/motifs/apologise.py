def apologise(text: str = "Sorry, my mistake."):
    """Apologise: say sorry for a mistake, looking at the person with a sad sound, head bowed and antennas down.

    text: text
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, duration=0.6)
    play_sound(sound="sad")
    set_antennas(left=1.0, right=1.0, duration=0.6)
    tilt_head(angle=0.4, duration=0.8)
    say(text=text)
    set_antennas(duration=0.5)
    if person is not None:
        look_at_person(person=person, duration=0.6)
    else:
        tilt_head(angle=0.0, duration=0.6)
