def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_trailhead_see_hiker_off():
    """Waves goodbye first and then walks with them (wrong: the goodbye is not after stopping)."""
    p = wait_until_walking()
    if p is None:
        return
    wave_front_leg(leg="right", times=3)
    walk(distance=2.0)
