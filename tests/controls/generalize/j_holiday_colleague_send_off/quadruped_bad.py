def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def j_holiday_colleague_send_off():
    """Waves and then trots after them (wrong: without following them)."""
    p = wait_until_leaving()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
    navigate_to_person(person=p, distance=1.2, timeout=6.0)
