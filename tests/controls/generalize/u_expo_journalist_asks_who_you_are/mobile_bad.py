def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_expo_journalist_asks_who_you_are():
    """Just welcomes them to the expo (wrong: it never says who it is)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello there! Welcome to the expo, enjoy the show.")
