def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_be_right_back_nod_wait():
    """Eye contact and two slow nods as they leave, a blue glow while it waits, then nothing more."""
    p = wait_until_leaving()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(2):
        tilt_head(angle=0.35, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
    set_light(color="blue", brightness=0.4)
    wait(seconds=4.0)
