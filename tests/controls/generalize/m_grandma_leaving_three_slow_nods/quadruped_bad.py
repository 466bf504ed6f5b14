def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def m_grandma_leaving_three_slow_nods():
    """Walks after her while nodding (wrong: don't trail after her)."""
    wait_until_walking()
    walk(distance=1.5, speed=0.4)
    for i in range(3):
        set_body_pose(pitch=0.3, speed_scale=0.4)
        set_body_pose(pitch=0.0, speed_scale=0.4)
