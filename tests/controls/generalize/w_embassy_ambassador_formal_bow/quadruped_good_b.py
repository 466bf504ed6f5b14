def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_embassy_ambassador_formal_bow():
    """Lowers its whole body, nose down, in a deep bow, and holds it."""
    p = wait_until_waving()
    if p is None:
        return
    set_body_pose(height=-0.15, pitch=0.25)
    wait(seconds=1.0)
    stand()
