def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_vet_child_kitten_soft_glow():
    """Once the child has stopped, a soft pink glow for four seconds, nothing else moving."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="pink", brightness=0.3, duration=4.0)
    wait(seconds=4.0)
