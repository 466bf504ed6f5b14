def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_yoga_instructor_stretch_up():
    """Points its nose up high, like reaching upwards, then stands normally."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    set_body_pose(height=0.05, pitch=-0.35, speed_scale=0.4)
    wait(seconds=1.5)
    stand()
