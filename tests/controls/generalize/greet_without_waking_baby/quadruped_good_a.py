def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def greet_without_waking_baby(leg: str = "right"):
    """When they stand still: face them and give one slow, small paw wave; no sound."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=0.6)
    wave_front_leg(leg=leg, times=1)
    wait(seconds=1.0)
