def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def greet_without_waking_baby(hold: float = 3.0):
    """A gentle warm pulse of light while keeping eye contact, then two small nods."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=0.6)
    look_at_person(person=p, speed=1.0)
    set_light(color="yellow", pattern="pulse", brightness=0.3)
    wait(seconds=hold)
    for i in range(2):
        tilt_head(angle=0.0, speed=0.8)
        look_at_person(person=p, speed=0.8)
    lights_off()
