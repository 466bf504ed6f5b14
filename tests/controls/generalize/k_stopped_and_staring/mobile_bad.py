def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_stopped_and_staring():
    """Just stares back without doing anything (wrong: do something friendly)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    wait(seconds=3.0)
