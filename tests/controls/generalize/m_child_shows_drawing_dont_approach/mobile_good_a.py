def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_child_shows_drawing_dont_approach():
    """Once he has stopped: eye contact, warm words and a nod, from where it stands."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Wow, I love your drawing! It's wonderful.")
    tilt_head(angle=0.25)
    look_at_person(person=p)
