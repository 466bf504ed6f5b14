def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_pharmacy_queue_crying_quietly():
    """Faces them, a dim blue glow and a slow body nod."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p, speed=0.5)
    set_leds(color="blue", brightness=0.3, duration=3.0)
    set_body_pose(pitch=0.25, speed_scale=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
    wait(seconds=1.0)
