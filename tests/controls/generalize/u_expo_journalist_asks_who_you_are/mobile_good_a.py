def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_expo_journalist_asks_who_you_are():
    """Once the journalist has stopped, looks at them and introduces itself."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello! I'm Robi, a service robot that guides visitors around the expo.")
