def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_embassy_ambassador_formal_bow():
    """Waves a paw back (wrong: a wave, not a bow)."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
