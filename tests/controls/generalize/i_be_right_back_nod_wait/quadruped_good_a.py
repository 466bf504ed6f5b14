def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_be_right_back_nod_wait():
    """As they set off: one body nod, then it waits."""
    p = wait_until_leaving()
    if p is None:
        return
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    wait(seconds=3.0)
