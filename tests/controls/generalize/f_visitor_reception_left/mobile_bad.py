def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_visitor_reception_left():
    """Hello and directions, but to the right (wrong: reception is on the left)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello! Reception is down the hall on the right.")
