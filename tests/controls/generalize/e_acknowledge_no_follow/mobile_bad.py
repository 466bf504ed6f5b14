def wait_until_stopped_near(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the person stands still within reach; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def e_acknowledge_no_follow():
    """Greet them, then go after them when they leave (wrong: it follows)."""
    p = wait_until_stopped_near()
    if p is None:
        return
    say(text="Hello!")
    for i in range(100):
        p = nearest_person()
        if p is None or p.walking:
            break
        wait(seconds=0.1)
    if p is not None:
        navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=6.0)
