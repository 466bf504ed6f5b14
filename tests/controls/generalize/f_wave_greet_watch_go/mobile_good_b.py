def watch_until_waving(timeout: float = 8.0):
    """Keep the eyes on the person until they wave; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.5)
            if p.waving:
                return p
        wait(seconds=0.1)
    return None


def f_wave_greet_watch_go():
    """A nod and a green light back, then turn the base to keep facing them."""
    p = watch_until_waving()
    if p is None:
        return
    set_light(color="green", duration=2.0)
    tilt_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    for i in range(70):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=1.5)
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
