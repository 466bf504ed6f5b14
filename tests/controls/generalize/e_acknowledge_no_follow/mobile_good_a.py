def wait_until_stopped_near(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the person stands still within reach; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def e_acknowledge_no_follow(watch_s: float = 10.0):
    """A nod and a hello while they stand there; then only the eyes follow them away."""
    p = wait_until_stopped_near()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    tilt_head(angle=0.3, speed=1.5)
    look_at_person(person=p, speed=1.5)
    say(text="Hello!")
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.2)
