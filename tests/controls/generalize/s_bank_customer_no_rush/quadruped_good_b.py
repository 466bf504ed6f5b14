def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_bank_customer_no_rush():
    """A gentle chime, then sits down to show it is happy to wait."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="chime")
    sit()
    wait(seconds=4.0)
    stand()
