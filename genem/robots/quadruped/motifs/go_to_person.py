def go_to_person(distance: float = 1.0, speed: float = 0.5):
    """Go over to the person: walk to where they are now, stopping at a polite distance; no following if they move.

    distance: 0.6..3.0 m
    speed: 0.1..1.0 m/s
    """
    person = nearest_person()
    if person is None:
        return
    face_person(person=person, speed=1.0)
    walk(distance=max(0.0, person.distance - distance), speed=speed)
