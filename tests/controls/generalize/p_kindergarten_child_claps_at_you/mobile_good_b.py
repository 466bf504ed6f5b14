def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_kindergarten_child_claps_at_you():
    """Turns to the child, nods twice and pulses yellow."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    set_light(color="yellow", pattern="pulse", duration=2.0)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
