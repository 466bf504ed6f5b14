def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_airport_gate_phone_call_small_nod():
    """Nods, but also tells them it'll help when they're done (wrong: not a word while they're on the phone)."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="I'll help you as soon as you're done.")
    tilt_head(angle=0.25)
    tilt_head(angle=0.0)
