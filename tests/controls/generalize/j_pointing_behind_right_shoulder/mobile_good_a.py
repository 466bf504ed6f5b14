def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_pointing_behind_right_shoulder():
    """Once they have stopped: the head swung far round to the right, held, then back to them."""
    p = wait_until_stopped()
    if p is None:
        return
    pan_head(angle=-2.3, speed=2.0)
    wait(seconds=1.5)
    look_at_person(person=p)
