def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None



def o_gym_reception_listen_base_still():
    """Keeps eye contact with the head only and nods every few seconds while they talk."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(3):
        wait(seconds=2.0)
        tilt_head(angle=0.25)
        look_at_person(person=p)
