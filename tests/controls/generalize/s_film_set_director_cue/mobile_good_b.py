def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_film_set_director_cue():
    """On the cue, turns to the director and rolls a metre towards them, then nods."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    move_forward(distance=1.0, speed=0.3)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
