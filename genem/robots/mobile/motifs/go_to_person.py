def go_to_person(distance: float = 1.0, speed: float = 0.4):
    """Go over to the person: drive to where they are now, stopping at a polite distance; no following if they move.

    distance: 0.6..3.0 m
    speed: 0.1..0.8 m/s
    """
    person = nearest_person()
    if person is None:
        return
    look_forward(speed=2.0)
    face_person(person=person, speed=1.0)
    move_forward(distance=max(0.0, person.distance - distance), speed=speed)
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, speed=2.0)
