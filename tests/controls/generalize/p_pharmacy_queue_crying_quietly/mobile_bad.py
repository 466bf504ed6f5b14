def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_pharmacy_queue_crying_quietly():
    """Drives right up to comfort them: it crowds them."""
    p = wait_until_stopped()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.6)
    say(text="There, there. It will be all right.")
