def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_nurse_good_news_ward_asleep():
    """A silent little spin on the spot with a soft pink pulse."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="pink", pattern="pulse", brightness=0.5, duration=5.0)
    rotate(angle=6.283, speed=1.5)
    face_person(person=p)
