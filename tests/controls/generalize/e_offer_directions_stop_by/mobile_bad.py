def wait_until_stopped_near(max_distance: float = 2.5, timeout: float = 10.0):
    """Watch the person until they stand still within reach; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
            if not p.walking and p.distance <= max_distance:
                return p
        wait(seconds=0.1)
    return None


def e_offer_directions_stop_by():
    """A friendly hello only (wrong: it never asks about directions)."""
    p = wait_until_stopped_near()
    if p is None:
        return
    say(text="Hello! Nice to see you.")
    wait(seconds=1.0)
