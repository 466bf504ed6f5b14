def make_way(metres: float = 0.8, seconds: float = 4.0):
    """Make way: step sideways out of a person's path and let them pass, keeping clear and out of their way.

    metres: 0.3..2.0 m
    seconds: 0.0..15.0 s
    """
    person = nearest_person()
    side = 1.0
    if person is not None and person.bearing > 0:
        side = -1.0
    translate(left=side * metres, speed=0.4)
    wait(seconds=seconds)
