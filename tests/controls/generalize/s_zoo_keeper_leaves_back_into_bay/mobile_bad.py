def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_zoo_keeper_leaves_back_into_bay():
    """Backs into the bay as soon as the keeper sets off (wrong: before they've turned the corner)."""
    p = wait_until_walking()
    if p is None:
        return
    move_forward(distance=-1.0, speed=0.3)
