def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_station_commuter_in_a_hurry():
    """The moment they stop: one short question."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="Hi, where do you need to go?")
    wait(seconds=1.0)
