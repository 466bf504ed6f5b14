def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_be_right_back_nod_wait():
    """Two quick nods, then sits down to wait, turning on the spot to keep them in view first."""
    p = wait_until_leaving()
    if p is None:
        return
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
    for i in range(30):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=0.8)
        wait(seconds=0.1)
    sit()
