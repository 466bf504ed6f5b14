def wait_until_stopped_near(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the person stands still within reach; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def e_acknowledge_no_follow():
    """Face them and wave a paw while they stand there, then stay put."""
    p = wait_until_stopped_near()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    wave_front_leg(leg="right", times=2)
    wait(seconds=5.0)
