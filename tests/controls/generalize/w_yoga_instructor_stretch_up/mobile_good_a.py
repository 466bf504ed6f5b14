def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_yoga_instructor_stretch_up():
    """When the instructor waves, tilts its head right up, holds it, then levels it again."""
    p = wait_until_waving()
    if p is None:
        return
    tilt_head(angle=-0.5)
    wait(seconds=2.0)
    tilt_head(angle=0.0)
