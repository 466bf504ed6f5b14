def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_busy_nod_stay():
    """Once they stand there: look at them, one quick nod, keep looking a moment."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    tilt_head(angle=0.3, speed=2.5)
    look_at_person(person=p, speed=2.5)
    wait(seconds=2.0)
