def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_busy_nod_stay():
    """A small, quick nod from where it stands (they stop almost straight ahead)."""
    p = wait_until_stopped()
    if p is None:
        return
    wait(seconds=0.5)
    set_body_pose(pitch=0.25, speed_scale=1.0)
    stand(speed_scale=1.0)
    wait(seconds=1.5)
