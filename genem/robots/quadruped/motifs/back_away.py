def back_away(metres: float = 0.5, speed: float = 0.3):
    """Back away: step backwards, facing the nearest person, to give space or retreat.

    metres: 0.1..5.0 m
    speed: 0.1..1.0 m/s
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    walk(distance=-metres, speed=speed)
