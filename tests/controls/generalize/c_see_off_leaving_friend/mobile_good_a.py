def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def c_see_off_leaving_friend(watch_s: float = 9.0):
    """When they set off, a spoken goodbye and a pink glow, then eyes on them for a while."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    say(text="Bye! Take care!", wait=False)
    set_light(color="pink", pattern="solid", brightness=0.6, duration=3.0)
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=1.5)
        wait(seconds=0.2)
