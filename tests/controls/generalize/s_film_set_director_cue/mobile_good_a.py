def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_film_set_director_cue():
    """Waits for the wave, then rolls one metre straight ahead."""
    p = wait_until_waving()
    if p is None:
        return
    move_forward(distance=1.0, speed=0.4)
