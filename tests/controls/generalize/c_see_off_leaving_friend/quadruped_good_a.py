def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def c_see_off_leaving_friend(watch_s: float = 10.0):
    """Wave a paw three times as they set off, then keep facing them."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    wave_front_leg(leg="right", times=3)
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.0)
        wait(seconds=0.2)
