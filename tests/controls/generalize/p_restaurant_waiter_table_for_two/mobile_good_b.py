def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_waiter_table_for_two():
    """Says hello as the guest comes in, then, once they have stopped, faces them and says five minutes."""
    q = wait_for_person(max_distance=3.5, timeout=10.0)
    if q is not None:
        look_at_person(person=q)
        say(text="Hello, welcome in!")
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    look_at_person(person=p)
    say(text="We'll have a table for two ready for you in five minutes. Would you like to wait at the bar?")
    look_at_person(person=p)
