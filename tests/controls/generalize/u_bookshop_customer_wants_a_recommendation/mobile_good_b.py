def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_bookshop_customer_wants_a_recommendation():
    """Nods, then asks whether they prefer a particular genre before suggesting anything."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    say(text="Of course! Which genre are you into: crime, fantasy or something else?")
