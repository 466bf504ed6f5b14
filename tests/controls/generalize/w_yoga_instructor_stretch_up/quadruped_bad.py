def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_yoga_instructor_stretch_up():
    """Crouches low (wrong: that is going down, not stretching up)."""
    p = wait_until_waving()
    if p is None:
        return
    set_body_pose(height=-0.2)
    wait(seconds=2.0)
    stand()
