def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def e_see_you_tomorrow_stay(watch_s: float = 5.0):
    """Call after them with a light, and follow them with the head only."""
    p = wait_until_walking()
    if p is None:
        return
    set_light(color="yellow", duration=2.0)
    say(text="Bye, see you tomorrow!", wait=False)
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.2)
