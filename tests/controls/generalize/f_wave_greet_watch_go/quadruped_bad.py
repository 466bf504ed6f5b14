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


def f_wave_greet_watch_go():
    """Waves back, then turns back to where it faced before (wrong: it stops watching them)."""
    p = face_until_waving()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
    rotate(angle=-math.atan2(p.y, p.x), speed=1.2)
    wait(seconds=5.0)
