def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_park_owner_says_stay():
    """Sits as they set off and stays sitting until they have turned the corner."""
    p = wait_until_walking()
    sit()
    for i in range(200):
        p = nearest_person()
        if p is not None and p.y > 0.5:
            break
        wait(seconds=0.1)
    wait(seconds=1.0)
