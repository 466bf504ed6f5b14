def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_pharmacy_queue_crying_quietly():
    """A slow nod and a soft blue pulse."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p, speed=0.8)
    set_light(color="blue", pattern="pulse", brightness=0.3, duration=3.0)
    tilt_head(angle=0.2, speed=0.5)
    tilt_head(angle=-0.2, speed=0.5)
    wait(seconds=2.0)
