def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_visitor_heads_off_goodbye_no_words():
    """Waves a paw when they arrive and does nothing as they leave (wrong: that is a hello, not a goodbye)."""
    p = wait_until_stopped()
    if p is None:
        return
    wave_front_leg(leg="right", times=3)
    wait(seconds=10.0)
