def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_busy_nod_stay():
    """Once they stand there: face them and dip the body once."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    set_body_pose(pitch=0.3, speed_scale=0.9)
    set_body_pose(pitch=0.0, speed_scale=0.9)
    wait(seconds=2.0)
