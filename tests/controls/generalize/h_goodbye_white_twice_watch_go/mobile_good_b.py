def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def h_goodbye_white_twice_watch_go():
    """Two white flashes switched by hand, then the head panned to their bearing as they go."""
    p = wait_until_leaving()
    if p is None:
        return
    for i in range(2):
        set_light(color="white", brightness=0.8, duration=0.3)
        wait(seconds=0.6)
    for i in range(160):
        p = nearest_person()
        if p is None:
            break
        pan_head(angle=p.bearing, speed=2.0)
        wait(seconds=0.1)
