def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_yoga_instructor_stretch_up():
    """Looks at her, then slowly raises its gaze to the ceiling for a long stretch."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=-0.6, speed=0.5)
    wait(seconds=1.5)
    look_forward(speed=0.5)
