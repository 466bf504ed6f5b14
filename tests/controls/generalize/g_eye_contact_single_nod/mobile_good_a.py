def wait_until_stopped(timeout: float = 10.0):
    """Wait until a person has come up and stopped within 2.5 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def g_eye_contact_single_nod():
    """Once they stop: look at their face, one nod, keep looking."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.1, speed=1.5)
    look_at_person(person=p)
    wait(seconds=2.0)
