def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_science_fair_count_to_three():
    """Counts out loud: one, two, three, one word at a time."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    for word in ["One", "two", "three!"]:
        say(text=word)
        wait(seconds=0.3)
