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


def g_wave_yellow_dont_chase():
    """A yellow blink and a paw wave back, staying where it is."""
    p = face_until_waving()
    if p is None:
        return
    set_leds(color="yellow", pattern="blink", duration=2.0)
    wave_front_leg(leg="right", times=2)
