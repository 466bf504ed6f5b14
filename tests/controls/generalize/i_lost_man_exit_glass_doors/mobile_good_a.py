def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_lost_man_exit_glass_doors():
    """Once he stops: eye contact and the way out."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello! The exit is through the glass doors right behind you.")
