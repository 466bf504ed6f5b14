def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_busy_nod_stay():
    """Drives up to them and nods (wrong: it leaves its spot)."""
    p = wait_until_stopped()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.9, speed=0.4, timeout=4.0)
    tilt_head(angle=0.3, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
