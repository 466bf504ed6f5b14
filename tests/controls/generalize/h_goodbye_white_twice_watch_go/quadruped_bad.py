def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def h_goodbye_white_twice_watch_go():
    """Three white flashes instead of two, then watches them go."""
    p = wait_until_leaving()
    if p is None:
        return
    set_leds(color="white", pattern="blink", duration=1.5)
    for i in range(160):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.0)
        wait(seconds=0.1)
