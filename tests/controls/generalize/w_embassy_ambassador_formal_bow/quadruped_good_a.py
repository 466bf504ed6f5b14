def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_embassy_ambassador_formal_bow():
    """Pitches its nose down in a bow, then stands straight again."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    set_body_pose(pitch=0.35, speed_scale=0.4)
    wait(seconds=0.5)
    stand(speed_scale=0.4)
