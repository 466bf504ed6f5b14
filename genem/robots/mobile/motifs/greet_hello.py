def greet_hello(text: str = "Hello! Nice to see you.", color: str = "green"):
    """Greet: a friendly spoken hello to the person, facing them with a nod and a green light.

    text: text
    color: colour
    """
    person = nearest_person()
    for i in range(20):  # someone still walking up: let them arrive (up to 6 s); not someone walking on by
        if person is None or not person.walking or person.distance < 2.0:
            break
        wait(seconds=0.3)
        now = nearest_person()
        if now is None or now.distance > person.distance - 0.02:
            break
        person = now
    if person is not None:
        face_person(person=person, speed=1.2)
        look_at_person(person=person, speed=2.5)
    set_light(color=color, pattern="solid", brightness=0.8, duration=2.5)
    tilt_head(angle=0.3, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    say(text=text)
