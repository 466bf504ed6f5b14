def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_nurse_good_news_ward_asleep():
    """Looks at her, blinks green and gives two happy nods, without a sound."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="green", pattern="blink", duration=2.0)
    for i in range(2):
        tilt_head(angle=0.2, speed=2.0)
        look_at_person(person=p, speed=2.0)
