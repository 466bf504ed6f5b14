def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def e_see_you_tomorrow_stay():
    """Go after them to say it (wrong: it does not stay where it is)."""
    p = wait_until_walking()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, speed=0.6, timeout=3.0)
    say(text="See you tomorrow!")
