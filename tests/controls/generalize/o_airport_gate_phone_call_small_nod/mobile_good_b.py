def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_airport_gate_phone_call_small_nod():
    """Meets their eyes, gives a slow nod, and keeps watching them quietly."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p, speed=1.0)
    tilt_head(angle=0.35, speed=1.0)
    look_at_person(person=p, speed=1.0)
    wait(seconds=2.0)
