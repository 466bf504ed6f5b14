def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_arrivals_hall_meet_ms_okafor():
    """Looks at the woman who waves and asks whether she is Ms Okafor."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Excuse me, are you Ms Okafor?")
