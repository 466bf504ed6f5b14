def wait_for_call(timeout: float = 5.0):
    """Return the person once they have called out, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def j_guarding_entrance_decline_shake():
    """Goes over to them (wrong: it mustn't leave its post)."""
    p = wait_for_call()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, timeout=10.0)
