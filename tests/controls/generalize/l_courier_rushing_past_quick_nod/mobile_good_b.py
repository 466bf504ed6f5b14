def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def l_courier_rushing_past_quick_nod():
    """Turns its head with them as they come, nods once as they cross, then keeps watching quietly."""
    p = wait_until_near(3.5)
    if p is None:
        return
    pan_head(angle=p.bearing, speed=2.0)
    tilt_head(angle=0.35, speed=2.5)
    tilt_head(angle=0.0, speed=2.5)
    for i in range(15):
        p = nearest_person()
        if p is not None:
            pan_head(angle=max(-2.5, min(2.5, p.bearing)), speed=2.0)
        wait(seconds=0.1)
