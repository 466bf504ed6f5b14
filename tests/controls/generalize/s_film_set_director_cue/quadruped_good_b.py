def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_film_set_director_cue():
    """On the cue, steps one metre forward and then gives a short beep."""
    p = wait_until_waving()
    if p is None:
        return
    translate(forward=1.0, speed=0.5)
    play_sound(sound="beep")
    wait(seconds=0.5)
