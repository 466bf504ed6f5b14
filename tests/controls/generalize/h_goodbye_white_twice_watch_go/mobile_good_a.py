def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def h_goodbye_white_twice_watch_go():
    """Two white flashes as they set off, then the head follows them round the corner."""
    p = wait_until_leaving()
    if p is None:
        return
    set_light(color="white", pattern="blink", duration=1.0)
    for i in range(160):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
