def approach_person(distance: float = 1.0, speed: float = 0.4):
    """Approach the person: go up to the nearest person and stop at a polite distance, facing them.

    distance: 0.6..3.0 m
    speed: 0.05..0.8 m/s
    """
    person = nearest_person()
    if person is None:
        pan_head(angle=0.6, speed=1.2)
        pan_head(angle=-0.6, speed=1.2)
        look_forward(speed=1.2)
        return
    for i in range(30):  # someone already coming closer: let them arrive first (up to 9 s)
        wait(seconds=0.3)
        now = nearest_person()
        if now is None or now.distance > person.distance - 0.03:
            break
        person = now
    look_forward(speed=2.0)  # the base turns to them: the head looks ahead, so the gaze stays on them
    navigate_to_person(person=person, distance=distance, speed=speed, timeout=20.0)
    look_at_person(person=person, speed=2.0)
