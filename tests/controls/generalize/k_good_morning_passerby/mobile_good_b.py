def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def k_good_morning_passerby():
    """Turns its head with them, nods and says morning while they pass."""
    p = wait_until_near(3.5)
    if p is None:
        return
    pan_head(angle=p.bearing, speed=2.0)
    say(text="Morning! Have a lovely day.", wait=False)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
    for i in range(20):
        p = nearest_person()
        if p is not None:
            pan_head(angle=max(-2.5, min(2.5, p.bearing)), speed=2.0)
        wait(seconds=0.1)
