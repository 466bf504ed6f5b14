def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def h_two_nods_green_stay_on_spot():
    """Turns on the spot to face them, a pulsing green and two deeper nods."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_light(color="green", pattern="pulse", duration=2.5)
    for i in range(2):
        tilt_head(angle=0.4, speed=1.2)
        tilt_head(angle=0.0, speed=1.2)
    wait(seconds=1.0)
