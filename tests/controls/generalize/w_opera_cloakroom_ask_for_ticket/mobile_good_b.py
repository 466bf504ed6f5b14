def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_opera_cloakroom_ask_for_ticket():
    """Looks at the guest and asks to see the cloakroom ticket."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.2)
    tilt_head(angle=0.0)
    say(text="Could you show me your cloakroom ticket?")
