def face_until_waving(timeout: float = 8.0):
    """Keep turning to face the person until they wave; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.2)
            if p.waving:
                return p
        wait(seconds=0.1)
    return None


def keep_facing(seconds: float, speed: float = 1.2):
    """Keep turning the base to face the nearest person for a while."""
    for i in range(int(seconds / 0.1)):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=speed)
        wait(seconds=0.1)


def f_wave_greet_watch_go():
    """A paw wave back, then keep facing them as they walk on."""
    p = face_until_waving()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
    keep_facing(seconds=7.0)
