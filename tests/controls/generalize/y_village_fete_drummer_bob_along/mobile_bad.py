def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the person once they are within max_distance metres, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < max_distance:
            return p
        wait(seconds=0.1)
    return None

def y_village_fete_drummer_bob_along():
    """Gives a single nod (wrong: not bobbing along)."""
    p = wait_until_within(3.0)
    if p is None:
        return
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
