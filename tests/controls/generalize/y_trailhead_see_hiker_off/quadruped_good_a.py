def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_trailhead_see_hiker_off():
    """Walks two metres with the hiker, then waves a paw goodbye."""
    p = wait_until_walking()
    if p is None:
        return
    walk(distance=2.0)
    wave_front_leg(leg="right", times=3)
