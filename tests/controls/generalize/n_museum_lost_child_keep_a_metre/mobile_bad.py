def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_museum_lost_child_keep_a_metre():
    """Drives right up to him to comfort him (wrong: no closer than a metre)."""
    p = wait_until_stopped()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.7, speed=0.3)
    look_at_person(person=p)
    say(text="Hello there, don't worry.")
