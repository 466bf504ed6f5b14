def go_part_way(fraction: float = 0.5, speed: float = 0.4):
    """Go part of the way: turn to the person and go that share of the way to them (0.5 is halfway), then wait.

    fraction: 0.1..0.9
    speed: 0.1..0.8 m/s
    """
    person = nearest_person()
    if person is None:
        return
    look_forward(speed=2.0)
    face_person(person=person, speed=1.0)
    move_forward(distance=person.distance * fraction, speed=speed)
    look_at_person(person=person, speed=2.0)
