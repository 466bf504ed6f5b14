def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_post_office_mind_the_dog():
    """Agrees, then follows her towards the door (wrong: it should stay where it is)."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="Sure!")
    navigate_to_person(person=p, distance=1.0, timeout=5.0)
