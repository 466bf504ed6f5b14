def wait_until_stopped(distance: float = 2.5, timeout: float = 10.0):
    """Return the person once they have come within distance and stopped walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def l_driver_wants_signature_shake_head():
    """Two quick shakes once they have stopped, then back to straight ahead."""
    p = wait_until_stopped(3.0)
    if p is None:
        return
    for i in range(2):
        pan_head(angle=0.4, speed=2.5)
        pan_head(angle=-0.4, speed=2.5)
    look_forward()
