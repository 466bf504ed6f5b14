def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def m_grandma_leaving_three_slow_nods():
    """Turns to her, then three nods held briefly at the bottom."""
    p = wait_until_walking()
    if p is not None:
        face_person(person=p)
    for i in range(3):
        set_body_pose(pitch=0.25, speed_scale=0.6)
        wait(seconds=0.3)
        set_body_pose(pitch=0.0, speed_scale=0.6)
