def wave_hello(color: str = "yellow", times: int = 2):
    """Wave hello without words: a cheerful, silent greeting (looks at the person, bobs the head, light on).

    color: colour
    times: 1..6
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, speed=2.5)
    set_light(color=color, pattern="wave", brightness=1.0, duration=0.6 * times + 0.4)
    for i in range(times):
        tilt_head(angle=0.25, speed=3.0)
        tilt_head(angle=-0.1, speed=3.0)
    tilt_head(angle=0.0, speed=2.0)
    wait(seconds=0.3)
