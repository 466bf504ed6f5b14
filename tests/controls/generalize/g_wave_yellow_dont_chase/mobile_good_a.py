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


def g_wave_yellow_dont_chase():
    """When she waves: blink yellow, a nod, then watch her go from where it stands."""
    p = watch_until_waving()
    if p is None:
        return
    set_light(color="yellow", pattern="blink", duration=2.0)
    tilt_head(angle=0.3, speed=2.0)
    look_at_person(person=p, speed=2.5)
    for i in range(30):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
