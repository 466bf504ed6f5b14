def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_embassy_ambassador_formal_bow():
    """When the ambassador waves, looks at them and makes a deep, slow bow of its head."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.5, speed=0.8)
    wait(seconds=0.5)
    tilt_head(angle=0.0, speed=0.8)
