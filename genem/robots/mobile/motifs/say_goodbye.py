def say_goodbye(text: str = "Goodbye! See you soon.", color: str = "green"):
    """Say goodbye: a friendly farewell to the person (looks at them, nods, says goodbye, light blinks).

    text: text
    color: colour
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, speed=2.0)
    set_light(color=color, pattern="blink", brightness=1.0, duration=2.0)
    tilt_head(angle=0.3, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    say(text=text)
