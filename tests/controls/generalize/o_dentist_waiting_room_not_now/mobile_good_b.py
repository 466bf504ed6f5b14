def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_dentist_waiting_room_not_now():
    """Looks at them, nods slowly, then turns away to its right and stays turned away."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    look_forward()
    rotate(angle=-2.0, speed=0.8)
    wait(seconds=3.0)
