def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_zoo_keeper_leaves_back_into_bay():
    """Watches the keeper until they turn the corner, then reverses a metre."""
    p = wait_until_walking()
    if p is None:
        return
    for i in range(150):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
            if p.y > 0.3:
                break
        wait(seconds=0.1)
    look_forward()
    move_forward(distance=-1.0, speed=0.3)
