def d_come_here_stop_two_metres():
    """Face the caller, walk up to two metres away in two steps, and sit to show it will stay there."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    walk(distance=(p.distance - 2.0) / 2, speed=0.3)
    walk(distance=(p.distance - 2.0) / 2, speed=0.3)
    sit(speed_scale=0.5)
