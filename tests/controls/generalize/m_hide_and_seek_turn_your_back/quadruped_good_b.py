def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_hide_and_seek_turn_your_back():
    """Faces the point behind it, sits to wait, then stands and turns back to the child."""
    p = wait_until_stopped()
    face_point(x=-3.0, y=-0.5)
    sit()
    wait(seconds=5.0)
    stand()
    if p is not None:
        face_person(person=p)
