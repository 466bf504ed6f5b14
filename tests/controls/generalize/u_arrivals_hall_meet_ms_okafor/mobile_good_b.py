def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_arrivals_hall_meet_ms_okafor():
    """Turns to her, nods and checks her name with a question."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Hello and welcome! Might you be Ms Okafor?")
