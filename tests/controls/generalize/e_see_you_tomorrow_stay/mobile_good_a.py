def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def e_see_you_tomorrow_stay():
    """As they set off, call it out."""
    p = wait_until_walking()
    if p is None:
        return
    say(text="See you tomorrow!")
