def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_film_set_director_cue():
    """Turns to watch the director while waiting (wrong: nothing may move before the cue)."""
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    p = wait_until_waving()
    if p is None:
        return
    walk(distance=1.0)
