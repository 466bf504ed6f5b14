def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_wedding_guest_asks_for_a_dance():
    """Only says it would love to and nods once (wrong: that is no dance)."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="I would love to dance with you!")
    tilt_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
