def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_reception_welcome_blue_light_only():
    """Turns its base to the visitor and nods, with a blue pulse; no words."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_light(color="blue", pattern="pulse", brightness=0.7, duration=3.0)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    wait(seconds=2.0)
