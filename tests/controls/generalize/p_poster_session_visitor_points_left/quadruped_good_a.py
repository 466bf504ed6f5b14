def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_poster_session_visitor_points_left():
    """Turns its base left towards the poster, then back to the visitor."""
    p = wait_until_stopped()
    if p is None:
        return
    rotate(angle=1.2)
    wait(seconds=1.5)
    q = nearest_person()
    if q is not None:
        face_person(person=q)
