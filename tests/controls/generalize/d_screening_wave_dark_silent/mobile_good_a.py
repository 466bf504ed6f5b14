def wait_until_waving(timeout: float = 10.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def d_screening_wave_dark_silent():
    """When they wave, look at them and nod once, then keep looking while they wave."""
    p = wait_until_waving(timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    tilt_head(angle=0.3, speed=1.5)
    tilt_head(angle=0.0, speed=1.5)
    for i in range(20):
        p = nearest_person()
        if p is None or not p.waving:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
