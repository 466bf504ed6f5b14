def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_umbrella_left_behind():
    """Wave a paw after them (wrong: they have their back to it; nothing they can hear)."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    wave_front_leg(leg="right", times=3)
    wait(seconds=1.0)
