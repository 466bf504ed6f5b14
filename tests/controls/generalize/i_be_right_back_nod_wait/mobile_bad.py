def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_be_right_back_nod_wait():
    """Nods, then follows them (wrong: it was to wait here)."""
    p = wait_until_leaving()
    if p is None:
        return
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    navigate_to_person(person=p, distance=1.2, timeout=8.0)
