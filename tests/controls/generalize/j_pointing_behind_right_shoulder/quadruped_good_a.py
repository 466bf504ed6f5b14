def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_pointing_behind_right_shoulder():
    """Turns round to the right on the spot, holds the look, then faces them again."""
    p = wait_until_stopped()
    if p is None:
        return
    rotate(angle=-2.4)
    wait(seconds=1.5)
    face_person(person=p)
