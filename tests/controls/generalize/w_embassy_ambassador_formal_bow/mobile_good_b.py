def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_embassy_ambassador_formal_bow():
    """Lowers its head and holds it down for a moment, then greets them formally."""
    p = wait_until_waving()
    if p is None:
        return
    tilt_head(angle=0.45)
    wait(seconds=1.0)
    tilt_head(angle=0.0)
    say(text="Good afternoon, Your Excellency.")
