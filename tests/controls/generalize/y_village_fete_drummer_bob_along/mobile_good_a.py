def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the person once they are within max_distance metres, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < max_distance:
            return p
        wait(seconds=0.1)
    return None

def y_village_fete_drummer_bob_along():
    """Nods along four times while the drummer passes."""
    p = wait_until_within(3.4)
    if p is None:
        return
    for i in range(4):
        tilt_head(angle=0.25, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
