def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_food_court_quiet_voice_edge_closer():
    """Turns to them and takes a small step closer."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    walk(distance=0.3, speed=0.2)
