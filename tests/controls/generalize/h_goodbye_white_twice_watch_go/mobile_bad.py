def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def h_goodbye_white_twice_watch_go():
    """Flashes white twice, then drives after them (wrong: it was to stay on its spot)."""
    p = wait_until_leaving()
    if p is None:
        return
    set_light(color="white", pattern="blink", duration=1.0)
    navigate_to_person(person=p, distance=1.5, timeout=15.0)
