def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_vet_child_kitten_soft_glow():
    """Looks up at the child and nods hello with a soft light (wrong: the head must stay still)."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="blue", brightness=0.3, duration=3.0)
    look_at_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
