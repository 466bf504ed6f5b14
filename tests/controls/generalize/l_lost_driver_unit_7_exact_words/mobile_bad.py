def wait_until_stopped(distance: float = 2.5, timeout: float = 10.0):
    """Return the person once they have come within distance and stopped walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def l_lost_driver_unit_7_exact_words():
    """Paraphrases it (wrong: exactly this)."""
    p = wait_until_stopped(2.5)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Unit seven is the last door on your right.")
