def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_be_right_back_nod_wait():
    """As they set off: one nod, then the head follows them from where it stands."""
    p = wait_until_leaving()
    if p is None:
        return
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    for i in range(40):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p)
        wait(seconds=0.1)
