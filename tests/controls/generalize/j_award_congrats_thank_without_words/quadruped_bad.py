def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_award_congrats_thank_without_words():
    """Walks right up to them with the happy sound (wrong: don't drive up to them)."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="happy")
    navigate_to_person(person=p, distance=0.8, timeout=6.0)
