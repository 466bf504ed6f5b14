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
    """Walk over to them and wave there (wrong: it leaves its spot)."""
    p = face_until_waving()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.6, timeout=5.0)
    wave_front_leg(leg="right", times=2)
