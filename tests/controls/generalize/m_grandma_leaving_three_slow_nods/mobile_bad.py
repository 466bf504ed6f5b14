def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def m_grandma_leaving_three_slow_nods():
    """Three quick nods at the default head speed (wrong: slow, a second or so each)."""
    wait_until_walking()
    for i in range(3):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
