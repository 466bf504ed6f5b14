def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_zoo_keeper_leaves_back_into_bay():
    """Watches them go, and once round the corner backs up a metre and lies down in the bay."""
    p = wait_until_walking()
    for i in range(150):
        p = nearest_person()
        if p is not None and p.y > 0.5:
            break
        wait(seconds=0.1)
    translate(forward=-1.0, speed=0.3)
    lie_down()
