def wait_for_call(timeout: float = 5.0):
    """Return the person once they have called out, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def j_guarding_entrance_decline_shake():
    """Once called: a look at them, a slower double shake, an apologetic word, and back to them."""
    p = wait_for_call()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(2):
        pan_head(angle=0.8, speed=1.5)
        pan_head(angle=-0.4, speed=1.5)
    look_at_person(person=p)
    say(text="Sorry, I can't leave the entrance.")
