def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_child_shows_drawing_dont_approach():
    """Drives up close to have a look before praising it (wrong: he's shy, don't move towards him)."""
    p = wait_until_stopped()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.8)
    look_at_person(person=p)
    say(text="I love it!")
