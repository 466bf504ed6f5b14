def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def j_holiday_colleague_send_off():
    """Says see you tomorrow (wrong: they're off for two weeks' holiday)."""
    p = wait_until_leaving()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    say(text="Bye! See you tomorrow!")
