def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_waiter_table_for_two():
    """Looks at the guest once they stop, welcomes them and gives the wait."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Good evening, welcome! A table for two will be free in about 5 minutes.")
