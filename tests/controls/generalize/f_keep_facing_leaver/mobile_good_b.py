def f_keep_facing_leaver():
    """Turn by their bearing now and then, the head on them in between."""
    for i in range(40):
        p = nearest_person()
        if p is None:
            return
        if abs(p.bearing) > 0.15:
            rotate(angle=p.bearing, speed=1.0)
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.4)
