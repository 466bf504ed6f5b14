def make_way(metres: float = 0.8, seconds: float = 4.0):
    """Make way: back out of a person's path and let them pass, keeping clear and out of their way.

    metres: 0.3..2.0 m
    seconds: 0.0..15.0 s
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person)
    move_forward(distance=-metres, speed=0.4)
    wait(seconds=seconds)
