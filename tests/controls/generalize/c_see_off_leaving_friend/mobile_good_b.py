def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def c_see_off_leaving_friend(watch_s: float = 12.0):
    """A happy sound and a nod as they go, and the head following them."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    play_sound(sound="happy")
    tilt_head(angle=0.25, speed=1.5)
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
