def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_busy_nod_stay():
    """Turn on the spot to face them, nod once, and go back to work."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    look_at_person(person=p, speed=2.0)
    wait(seconds=0.5)
    tilt_head(angle=0.35, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    wait(seconds=1.0)
    rotate(angle=-p.bearing, speed=1.0)
