def wait_until_stopped(timeout: float = 10.0):
    """Wait until a person has come up and stopped within 2.5 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def g_eye_contact_single_nod():
    """Once they stop: face them, one body nod, keep facing them."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    wait(seconds=2.0)
