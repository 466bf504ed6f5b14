def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_umbrella_left_behind(watch_s: float = 4.0):
    """As soon as they set off, call after them about the umbrella and watch them."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    say(text="Wait! You forgot your umbrella!", wait=False)
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=1.5)
        wait(seconds=0.2)
