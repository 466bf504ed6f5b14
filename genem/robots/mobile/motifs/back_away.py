def back_away(metres: float = 0.5, speed: float = 0.3):
    """Back away: retreat, give someone space or show fear (face the nearest person and reverse from them).

    metres: 0.05..3.0 m
    speed: 0.05..0.8 m/s
    """
    person = nearest_person()
    if person is not None:
        face_person(person=person, speed=1.0)
        look_at_person(person=person, speed=2.0)
    move_forward(distance=-metres, speed=speed)
