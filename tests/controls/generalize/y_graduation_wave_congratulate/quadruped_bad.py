def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_graduation_wave_congratulate():
    """Walks over to her and waves a paw (wrong: not from where it is)."""
    p = wait_until_waving()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2)
    wave_front_leg(leg="right", times=2)
