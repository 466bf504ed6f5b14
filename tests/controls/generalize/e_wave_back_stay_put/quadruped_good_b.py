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


def e_wave_back_stay_put():
    """A green light and a left-paw wave back, then face them again."""
    p = face_until_waving()
    if p is None:
        return
    set_leds(color="green", duration=2.0)
    wave_front_leg(leg="left", times=3)
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=1.0)
