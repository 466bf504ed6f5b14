def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_park_owner_says_stay():
    """Sits briefly, then gets up and trots after them (wrong: it should stay)."""
    p = wait_until_walking()
    sit()
    wait(seconds=2.0)
    stand()
    walk(distance=1.5)
