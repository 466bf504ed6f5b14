def wait_until_stopped(timeout: float = 10.0):
    """Wait until a person has come up and stopped within 2.5 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def g_courier_front_desk():
    """Once they stop: eye contact, then the directions, still looking at them."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello! Please leave the parcel at the front desk.")
    look_at_person(person=p)
    wait(seconds=1.0)
