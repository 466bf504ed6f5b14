def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def greet_without_waking_baby(depth: float = 0.3):
    """When they stand still: eye contact, a slow nod and a soft pink light; no words."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.0)
    set_light(color="pink", pattern="solid", brightness=0.3, duration=4.0)
    face_tilt = -math.atan2(0.4, max(0.3, p.distance))
    tilt_head(angle=face_tilt + depth, speed=0.8)
    look_at_person(person=p, speed=0.8)
    wait(seconds=2.0)
