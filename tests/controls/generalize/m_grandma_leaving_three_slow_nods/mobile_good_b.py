def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def m_grandma_leaving_three_slow_nods():
    """Looks at her as she goes, three deeper nods with a pause at the bottom."""
    p = wait_until_walking()
    if p is not None:
        look_at_person(person=p)
    for i in range(3):
        tilt_head(angle=0.4, speed=0.8)
        wait(seconds=0.3)
        tilt_head(angle=0.0, speed=0.8)
        wait(seconds=0.2)
